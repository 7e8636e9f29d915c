// Endpoints announce their types (TransportConfig::type_object): a raw Fast
// DDS participant of the same domain, listening to discovery, sees the
// weights writer's XTypes type object (the struct of flatslide.idl with its
// six members) and no type information (which Cyclone DDS rejects); with the
// key off it sees the writer and no type.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastrtps/types/TypeObject.h>
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <utility>

#include "test_util.h"

namespace flatslide::transport::test {
namespace {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace types = eprosima::fastrtps::types;

struct SeenWriter {
  bool found = false;
  bool information = false;  // XTypes type information naming a complete type
  std::string type_name;     // from the complete type object
  size_t members = 0;
};

// Records what discovery says of the writers of one topic.
class WriterWatch : public dds::DomainParticipantListener {
 public:
  explicit WriterWatch(std::string topic) : topic_(std::move(topic)) {}

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    if (info.info.topicName().to_string() != topic_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    seen_.found = true;
    seen_.information = info.info.has_type_information() && info.info.type_information().assigned() &&
                        info.info.type_information().type_information.complete().typeid_with_size().type_id()._d() ==
                            types::EK_COMPLETE;
    if (info.info.has_type() && info.info.type().m_type_object._d() == types::EK_COMPLETE) {
      const types::CompleteStructType& s = info.info.type().m_type_object.complete().struct_type();
      seen_.type_name = s.header().detail().type_name();
      seen_.members = s.member_seq().size();
    }
  }

  SeenWriter seen() {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }

 private:
  std::string topic_;
  std::mutex mutex_;
  SeenWriter seen_;
};

// What a bare participant of `config`'s domain learns of the weights writer
// of a Node built from `config`.
SeenWriter watch_weights_writer(const TransportConfig& config) {
  WriterWatch watch(config.topic_prefix + "/weights");
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipant* bare = factory->create_participant(
      static_cast<dds::DomainId_t>(config.domain_id), dds::PARTICIPANT_QOS_DEFAULT, &watch,
      dds::StatusMask::none());
  EXPECT_NE(bare, nullptr);
  SeenWriter seen;
  {
    Node node(config, "typed");
    auto writer = node.weights_writer();
    EXPECT_TRUE(eventually([&] { return watch.seen().found; })) << "the bare participant never saw the writer";
    seen = watch.seen();
  }
  if (bare != nullptr) {
    bare->set_listener(nullptr);
    factory->delete_participant(bare);
  }
  return seen;
}

TEST(TypeObject, WritersAnnounceTheirTypeObject) {
  const SeenWriter seen = watch_weights_writer(test_config());
  EXPECT_TRUE(seen.found);
  EXPECT_FALSE(seen.information);
  EXPECT_EQ(seen.type_name, "WeightsPacket");  // fastddsgen 2.x leaves the modules out here
  EXPECT_EQ(seen.members, 6u);  // protocol_version, version, learner_updates, architecture, blob, checksum
}

TEST(TypeObject, OffAnnouncesNoType) {
  TransportConfig c = test_config();
  c.type_object = false;
  c.topic_prefix += "off";
  const SeenWriter seen = watch_weights_writer(c);
  EXPECT_TRUE(seen.found);
  EXPECT_FALSE(seen.information);
  EXPECT_EQ(seen.type_name, "");
}

}  // namespace
}  // namespace flatslide::transport::test
