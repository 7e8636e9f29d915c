// Per message type: its IDL type and Fast DDS type support. Internal.
#pragma once

#include <cstdint>
#include <exception>

#include <string>

#include "endpoint.h"
#include "flatslide/idl/flatslidePubSubTypes.h"
#include "flatslide/protocol.h"

namespace flatslide::transport::detail {

// The protocol_version a sample that failed to decode carries out of
// GuardedSupport::deserialize: Reader<T>::take drops and counts it.
inline constexpr uint32_t kUndecodable = 0xFFFFFFFFu;

// The generated type support with a deserialize that never throws. Why:
// fastcdr throws BadParamException on a bad encapsulation byte or a boolean
// byte other than 0 or 1, which the generated code does not catch, so one
// malformed sample from any participant on the domain ended the receiving
// process. Fast DDS 2.9 hands a sample out even when deserialize returns
// false, so the failure is also marked in the sample itself.
// Fast DDS drops a sample whose deserialize returns false; the count and
// the last reason let Reader<T>::take report them (ReaderCore reads them).
template <class Support, class Type>
class GuardedSupport : public Support, public DecodeFailures {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    std::string why = "cut short";
    try {
      if (Support::deserialize(payload, data)) return true;
    } catch (const std::exception& e) {  // fastcdr's exceptions and bad_alloc
      why = e.what();
    }
    static_cast<Type*>(data)->protocol_version(kUndecodable);
    add(why + " (" + std::to_string(payload->length) + " bytes)");
    return false;
  }
};

template <class T>
struct Idl;

#define FLATSLIDE_IDL(T)                                         \
  template <>                                                    \
  struct Idl<protocol::T> {                                      \
    using type = msg::T;                                         \
    using support = GuardedSupport<msg::T##PubSubType, msg::T>;  \
  };
FLATSLIDE_IDL(TransitionBatch)
FLATSLIDE_IDL(EpisodeResult)
FLATSLIDE_IDL(WeightsPacket)
FLATSLIDE_IDL(CurriculumBroadcast)
FLATSLIDE_IDL(SampleRequest)
FLATSLIDE_IDL(SampleReply)
FLATSLIDE_IDL(Command)
FLATSLIDE_IDL(StatusReport)
FLATSLIDE_IDL(EvalReport)
#undef FLATSLIDE_IDL

}  // namespace flatslide::transport::detail
