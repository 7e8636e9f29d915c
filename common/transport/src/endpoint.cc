// WriterCore and ReaderCore: DataWriter / DataReader lifetimes and calls.
#include "endpoint.h"

#include <sstream>

#include <stdexcept>

namespace flatslide::transport::detail {
namespace dds = eprosima::fastdds::dds;
namespace {

constexpr int kWriteAttempts = 5;  // TIMEOUT retries: KEEP_ALL-like full histories (notes)

std::string code_name(const ReturnCode_t& rc) {
  switch (rc()) {
    case ReturnCode_t::RETCODE_TIMEOUT: return "TIMEOUT";
    case ReturnCode_t::RETCODE_OUT_OF_RESOURCES: return "OUT_OF_RESOURCES";
    case ReturnCode_t::RETCODE_PRECONDITION_NOT_MET: return "PRECONDITION_NOT_MET";
    case ReturnCode_t::RETCODE_NOT_ENABLED: return "NOT_ENABLED";
    case ReturnCode_t::RETCODE_BAD_PARAMETER: return "BAD_PARAMETER";
    default: return "return code " + std::to_string(rc());
  }
}

[[noreturn]] void refuse(const std::string& what, const std::string& profile, const Participant& p) {
  throw std::runtime_error("transport: Fast DDS could not create the " + what + " (profile '" + profile +
                           "' of " + p.profiles_file() + ")");
}

}  // namespace

WriterCore::WriterCore(std::shared_ptr<Participant> participant, const std::string& topic,
                       dds::TopicDataType* type, const std::string& profile)
    : participant_(std::move(participant)), type_(type), topic_name_(topic) {
  topic_ = participant_->acquire_topic(topic, type);
  writer_ = participant_->publisher()->create_datawriter_with_profile(topic_, profile);
  if (writer_ == nullptr) {
    participant_->release_topic(topic_);
    refuse("writer of " + topic, profile, *participant_);
  }
  type_ = writer_->get_type().get();
  scratch_ = type_->createData();
}

WriterCore::~WriterCore() {
  type_->deleteData(scratch_);
  participant_->publisher()->delete_datawriter(writer_);
  participant_->release_topic(topic_);
}

std::string WriterCore::write(void* sample) {
  ReturnCode_t rc = ReturnCode_t::RETCODE_OK;
  for (int attempt = 0; attempt < kWriteAttempts; ++attempt) {
    // The ReturnCode_t overload (write(void*) returns a bool: notes' trap).
    rc = writer_->write(sample, dds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_TIMEOUT) break;
  }
  return rc == ReturnCode_t::RETCODE_OK ? std::string() : topic_name_ + ": DDS refused the sample (" + code_name(rc) + ")";
}

bool WriterCore::wait_acknowledged(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count() < 0 ? 0 : timeout.count();
  const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ms / 1000),
                                         static_cast<uint32_t>(ms % 1000) * 1000000u);
  return writer_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
}

int WriterCore::matched() const {
  dds::PublicationMatchedStatus s;
  writer_->get_publication_matched_status(s);
  return s.current_count;
}

ReaderCore::ReaderCore(std::shared_ptr<Participant> participant, const std::string& topic,
                       dds::TopicDataType* type, const std::string& profile)
    : participant_(std::move(participant)), type_(type), topic_name_(topic) {
  topic_ = participant_->acquire_topic(topic, type);
  reader_ = participant_->subscriber()->create_datareader_with_profile(topic_, profile);
  if (reader_ == nullptr) {
    participant_->release_topic(topic_);
    refuse("reader of " + topic, profile, *participant_);
  }
  type_ = reader_->type().get();
  failures_ = dynamic_cast<const DecodeFailures*>(type_);
  scratch_ = type_->createData();
}

ReaderCore::~ReaderCore() {
  type_->deleteData(scratch_);
  participant_->subscriber()->delete_datareader(reader_);
  participant_->release_topic(topic_);
}

bool ReaderCore::take() {
  dds::SampleInfo info;
  while (reader_->take_next_sample(scratch_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::ostringstream guid;
    guid << info.sample_identity.writer_guid();
    sender_ = guid.str();
    return true;
  }
  return false;
}

bool ReaderCore::wait(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count() < 0 ? 0 : timeout.count();
  const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ms / 1000), static_cast<uint32_t>(ms % 1000) * 1000000u);
  return reader_->wait_for_unread_message(d);
}

int ReaderCore::matched() const {
  dds::SubscriptionMatchedStatus s;
  reader_->get_subscription_matched_status(s);
  return s.current_count;
}

int ReaderCore::alive_writers() const {
  dds::LivelinessChangedStatus s;
  reader_->get_liveliness_changed_status(s);
  return s.alive_count;
}

}  // namespace flatslide::transport::detail
