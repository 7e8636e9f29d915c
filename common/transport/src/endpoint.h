// Untyped DDS endpoints: a DataWriter or DataReader of one topic, created
// from the XML profile "<kind>_writer" / "<kind>_reader", with one scratch
// sample of the IDL type for conversions. Internal to flatslide_transport.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "participant.h"

namespace flatslide::transport::detail {

// What a type support could not decode (topics.h's GuardedSupport): the
// count since it was made and the last reason. Thread-safe.
class DecodeFailures {
 public:
  virtual ~DecodeFailures() = default;
  uint64_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  std::string last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }

 protected:
  void add(std::string why) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
    last_ = std::move(why);
  }

 private:
  mutable std::mutex mutex_;
  uint64_t count_ = 0;
  std::string last_;
};

class WriterCore {
 public:
  // Throws std::runtime_error when the profile is missing or DDS refuses.
  WriterCore(std::shared_ptr<Participant> participant, const std::string& topic,
             eprosima::fastdds::dds::TopicDataType* type, const std::string& profile);
  ~WriterCore();
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  // Publishes the IDL sample; retries a few times on TIMEOUT (a full
  // history). Empty on success, else what DDS said.
  std::string write(void* sample);
  int matched() const;
  bool wait_acknowledged(std::chrono::milliseconds timeout);
  void* scratch() const { return scratch_; }
  const std::string& topic() const { return topic_name_; }

 private:
  std::shared_ptr<Participant> participant_;
  eprosima::fastdds::dds::TopicDataType* type_;  // owned by the participant's TypeSupport
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  void* scratch_ = nullptr;
  std::string topic_name_;
};

class ReaderCore {
 public:
  ReaderCore(std::shared_ptr<Participant> participant, const std::string& topic,
             eprosima::fastdds::dds::TopicDataType* type, const std::string& profile);
  ~ReaderCore();
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  // Takes the next sample with data into scratch(); false when none waits.
  bool take();
  bool wait(std::chrono::milliseconds timeout);
  int matched() const;
  int alive_writers() const;
  void* scratch() const { return scratch_; }
  const std::string& topic() const { return topic_name_; }
  // The writer GUID of the last sample taken (names a bad message's sender).
  const std::string& sender() const { return sender_; }
  // Samples of this topic's type the participant could not decode (dropped
  // by Fast DDS before take), and the last one's reason.
  uint64_t undecodable() const { return failures_ ? failures_->count() : 0; }
  std::string last_undecodable() const { return failures_ ? failures_->last() : ""; }

 private:
  std::shared_ptr<Participant> participant_;
  eprosima::fastdds::dds::TopicDataType* type_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  void* scratch_ = nullptr;
  std::string topic_name_;
  std::string sender_;
  const DecodeFailures* failures_ = nullptr;
};

}  // namespace flatslide::transport::detail
