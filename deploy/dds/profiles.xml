<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 QoS of flatslide's topics (common/transport loads this file
     before creating participants). One data_writer and one data_reader
     profile per topic kind, "<kind>_writer" / "<kind>_reader"; topic
     "<prefix>/<kind>". Discovery (multicast / peers / server) and dropping
     shared memory are set in code from TransportConfig on top of
     "flatslide_participant". Figures behind the choices:
     ../shared/notes/fast-dds-2.9.md. Durations: sec + nanosec. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
<profiles>
  <transport_descriptors>
    <!-- Large samples crawl with the 512 KB default segment. -->
    <transport_descriptor>
      <transport_id>flatslide_shm</transport_id>
      <type>SHM</type>
      <segment_size>33554432</segment_size>          <!-- 32 MB -->
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>flatslide_udp</transport_id>
      <type>UDPv4</type>
      <sendBufferSize>4194304</sendBufferSize>       <!-- 4 MB -->
      <receiveBufferSize>4194304</receiveBufferSize> <!-- 4 MB -->
    </transport_descriptor>
  </transport_descriptors>

  <participant profile_name="flatslide_participant">
    <rtps>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>flatslide_shm</transport_id>
        <transport_id>flatslide_udp</transport_id>
      </userTransports>
      <builtin>
        <discovery_config>
          <!-- a dead participant is removed after 3 s (default 20 s stalls writers) -->
          <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
          <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>

  <!-- transitions: actors -> replay; KEEP_LAST never stalls a writer on a killed reader (KEEP_ALL: 20 s) -->
  <data_writer profile_name="transitions_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="transitions_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- episodes: actors -> learner, monitor -->
  <data_writer profile_name="episodes_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="episodes_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- weights: learner -> actors, evaluator: late joiners get the last sample -->
  <data_writer profile_name="weights_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="weights_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- curriculum: learner -> actors: late joiners get the last sample -->
  <data_writer profile_name="curriculum_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="curriculum_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>TRANSIENT_LOCAL</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- sample_request: learner -> replay -->
  <data_writer profile_name="sample_request_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="sample_request_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- sample_reply: replay -> one learner (a topic per learner) -->
  <data_writer profile_name="sample_reply_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="sample_reply_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- command: learner -> replay, run_local -> all -->
  <data_writer profile_name="command_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="command_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- status: heartbeats; a dead writer loses liveliness after 1 s -->
  <data_writer profile_name="status_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
      <liveliness>
        <kind>AUTOMATIC</kind>
        <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
      </liveliness>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="status_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
      <liveliness>
        <kind>AUTOMATIC</kind>
        <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period>
      </liveliness>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>

  <!-- eval: evaluator -> monitor, learner -->
  <data_writer profile_name="eval_writer">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod> <!-- 100 ms -->
      <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_writer>
  <data_reader profile_name="eval_reader">
    <topic>
      <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
    </topic>
    <qos>
      <reliability>
        <kind>RELIABLE</kind>
        <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time> <!-- 100 ms -->
      </reliability>
      <durability><kind>VOLATILE</kind></durability>
      <data_sharing><kind>OFF</kind></data_sharing>
    </qos>
    <times>
      <initialAcknackDelay><sec>0</sec><nanosec>1000000</nanosec></initialAcknackDelay>
      <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
    </times>
    <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
  </data_reader>
</profiles>
</dds>
