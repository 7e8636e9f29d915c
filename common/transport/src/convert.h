// Exact conversions between the protocol types (protocol.h) and the IDL
// types generated from idl/flatslide.idl (doubles copied bit for bit).
// to_idl sets protocol_version to kProtocolVersion. from_idl returns "" or a
// sentence naming what does not fit (an enum value out of range, a count
// that does not fit); the caller still runs validate(). Internal to
// flatslide_transport (and its tests).
#pragma once

#include <string>

#include "flatslide/idl/flatslide.h"
#include "flatslide/protocol.h"

namespace flatslide::transport {

void to_idl(const Transition& in, msg::Transition& out);
std::string from_idl(const msg::Transition& in, Transition& out);

#define FLATSLIDE_CONVERT(T)                          \
  void to_idl(const protocol::T& in, msg::T& out);    \
  std::string from_idl(const msg::T& in, protocol::T& out);
FLATSLIDE_CONVERT(TransitionBatch)
FLATSLIDE_CONVERT(EpisodeResult)
FLATSLIDE_CONVERT(WeightsPacket)
FLATSLIDE_CONVERT(CurriculumBroadcast)
FLATSLIDE_CONVERT(SampleRequest)
FLATSLIDE_CONVERT(SampleReply)
FLATSLIDE_CONVERT(Command)
FLATSLIDE_CONVERT(StatusReport)
FLATSLIDE_CONVERT(EvalReport)
#undef FLATSLIDE_CONVERT

}  // namespace flatslide::transport
