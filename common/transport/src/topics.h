// Per message type: its IDL type and Fast DDS type support. Internal.
#pragma once

#include "flatslide/idl/flatslidePubSubTypes.h"
#include "flatslide/protocol.h"

namespace flatslide::transport::detail {

template <class T>
struct Idl;

#define FLATSLIDE_IDL(T)                 \
  template <>                            \
  struct Idl<protocol::T> {              \
    using type = msg::T;                 \
    using support = msg::T##PubSubType;  \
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
