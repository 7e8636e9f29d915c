// The Fast DDS side of a Node: the DomainParticipant with its publisher,
// subscriber, registered types and shared topics. Shared (std::shared_ptr)
// by the Node and every endpoint, so it goes last. Internal to
// flatslide_transport (and its tests).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "flatslide/transport.h"

namespace flatslide::transport::detail {

class Participant {
 public:
  // Throws std::runtime_error with a sentence.
  Participant(const TransportConfig& config, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `name` of `type` (registered on first use; `type` is owned
  // from here on). Counted: release_topic() once per acquire_topic().
  eprosima::fastdds::dds::Topic* acquire_topic(const std::string& name,
                                               eprosima::fastdds::dds::TopicDataType* type);
  void release_topic(eprosima::fastdds::dds::Topic* topic);

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const std::string& profiles_file() const { return profiles_file_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, std::pair<eprosima::fastdds::dds::Topic*, int>> topics_;  // name -> (topic, users)
  std::mutex mutex_;
  std::string profiles_file_;
  bool type_object_ = true;  // TransportConfig::type_object
};

// Loads the XML profiles once per process; throws when the file is missing
// or Fast DDS rejects it.
void load_profiles(const std::string& path);

}  // namespace flatslide::transport::detail
