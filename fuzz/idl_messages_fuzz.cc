// Every DDS message of idl/flatslide.idl as a DataReader of its topic gets
// it: the first byte picks the type (kReceivers, in topics.h's order), the
// rest is the sample's serialized payload (the 4-byte encapsulation, then
// CDR), what any participant of the domain can send. The payload takes the
// way of a received sample into a process:
//  1. the topic's type support (topics.h's Idl<T>::support, GuardedSupport)
//     deserializes it, as Fast DDS 2.9.1 does in DataReader::take_next_sample,
//     which drops the sample when that returns false (transport test
//     Reject.UndecodablePayloadIsDroppedNotFatal);
//  2. Reader<T>::take's checks (endpoints.cc): protocol_version, from_idl
//     (convert.h), protocol::validate.
// Neither step lets an exception out, so this harness catches none: a
// rejection is a failed decode, a wrong version, a from_idl sentence or a
// validate() sentence; any exception, a crash or a sanitizer report is a
// bug (the generated support alone threw fastcdr's BadParamException on a
// bad encapsulation or boolean byte, which ended the receiving process).
// A fresh sample per input (the reader reuses one scratch sample) keeps
// every input reproducible on its own.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "convert.h"
#include "flatslide/protocol.h"
#include "topics.h"

namespace {
using namespace flatslide;

// One received payload of T's topic, through production's steps above.
template <class T>
void receive(const uint8_t* bytes, size_t size) {
  using Idl = transport::detail::Idl<T>;
  static typename Idl::support support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, bytes, size);
  payload.length = static_cast<uint32_t>(size);
  typename Idl::type sample;
  if (!support.deserialize(&payload, &sample)) return;  // dropped, as Fast DDS does
  if (sample.protocol_version() != protocol::kProtocolVersion) return;
  T message;
  if (!transport::from_idl(sample, message).empty()) return;
  (void)protocol::validate(message);
}

using Receive = void (*)(const uint8_t*, size_t);
constexpr Receive kReceivers[] = {
    receive<protocol::TransitionBatch>, receive<protocol::EpisodeResult>,
    receive<protocol::WeightsPacket>,   receive<protocol::CurriculumBroadcast>,
    receive<protocol::SampleRequest>,   receive<protocol::SampleReply>,
    receive<protocol::Command>,         receive<protocol::StatusReport>,
    receive<protocol::EvalReport>};
constexpr size_t kTypes = sizeof(kReceivers) / sizeof(kReceivers[0]);
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  kReceivers[data[0] % kTypes](data + 1, size - 1);
  return 0;
}
