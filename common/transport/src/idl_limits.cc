// The limits that idl/flatslide.idl and the protocol both state, tied at
// compile time: the IDL bounds its sequences with its constants
// (sequence<ObjectRecord, MAX_OBJECTS> and so on), the protocol's validate()
// uses its own; if the two disagree, a message one side accepts the other
// refuses (or the serializer throws). fastddsgen 2.x emits each IDL
// constant as a `const` of namespace msg with the constant's IDL name.
#include "flatslide/idl/flatslide.h"
#include "flatslide/protocol.h"
#include "flatslide/transition.h"

namespace flatslide::transport {
namespace {

#define FLATSLIDE_SAME_LIMIT(idl, cpp) \
  static_assert(msg::idl == cpp, "idl/flatslide.idl's " #idl " differs from " #cpp)
FLATSLIDE_SAME_LIMIT(MAX_OBJECTS, static_cast<uint32_t>(kMaxObjects));           // objects
FLATSLIDE_SAME_LIMIT(MAX_BATCH, protocol::kMaxBatchTransitions);                  // transitions
FLATSLIDE_SAME_LIMIT(MAX_WEIGHTS_BYTES, protocol::kMaxWeightsBytes);             // bytes
FLATSLIDE_SAME_LIMIT(MAX_STATUS_VALUES, protocol::kMaxStatusValues);             // values
FLATSLIDE_SAME_LIMIT(MAX_TEXT, protocol::kMaxText);                              // characters
#undef FLATSLIDE_SAME_LIMIT

}  // namespace
}  // namespace flatslide::transport
