// Transitions (states, objects, action, reward) between protocol and IDL
// form, field by field from the one definition in transition_fields.h: the
// IDL member of each field has the field's name (and must have its wire
// type, checked below), so a field added there is converted here or the
// build fails.
#include <array>
#include <string>
#include <string_view>
#include <type_traits>

#include "convert.h"
#include "flatslide/transition_fields.h"

namespace flatslide::transport {
namespace {

// The IDL type of each member type: numbers as they are, enums and bool
// arrays as octets.
template <class T>
  requires std::is_arithmetic_v<T>
T wire(T v) {
  return v;
}
uint8_t wire(ShapeKind k) { return static_cast<uint8_t>(k); }
uint8_t wire(const std::array<bool, 4>& edges) {  // bit i: edge i
  uint8_t bits = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) bits |= static_cast<uint8_t>(edges[i] << i);
  return bits;
}

// Back: "" or what does not fit. A wire type other than the member's does
// not compile.
template <class T>
  requires std::is_arithmetic_v<T>
std::string unwire(T w, T& out) {
  out = w;
  return {};
}
std::string unwire(uint8_t w, ShapeKind& out) {
  if (w >= kAllShapeKinds.size()) return "shape kind " + std::to_string(w) + " is no shape";
  out = static_cast<ShapeKind>(w);
  return {};
}
std::string unwire(uint8_t w, std::array<bool, 4>& edges) {
  if (w >= 1u << edges.size()) return "table_graspable has bits beyond the 4 edges";
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = (w >> i) & 1;
  return {};
}

// The functions below name their input `in` and output `out`.
#define FLATSLIDE_TO_IDL(name, member)                                                        \
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(out.name())>,                      \
                               decltype(wire(in.member))>,                                     \
                "idl/flatslide.idl gives " #name " another type than its member's wire type"); \
  out.name(wire(in.member));
#define FLATSLIDE_FROM_IDL(name, member) \
  if (std::string e = unwire(in.name(), out.member); !e.empty()) return e;
// Each struct packs its bools into one octet, `flags`.
#define FLATSLIDE_BIT(octet, bit, member) \
  static_assert(std::string_view(#octet) == "flags", #bit ": the IDL packs flags into `flags`");
#define FLATSLIDE_MASK(octet, bit, member) | msg::bit
#define FLATSLIDE_SET_BIT(octet, bit, member) | (in.member ? msg::bit : 0)
#define FLATSLIDE_GET_BIT(octet, bit, member) out.member = (in.octet() & msg::bit) != 0;

FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_BIT)
FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_BIT)
constexpr uint8_t kObjectFlags = 0 FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_MASK);
constexpr uint8_t kTransitionFlags = 0 FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_MASK);

void object_to_idl(const ObjectRecord& in, msg::ObjectRecord& out) {
  FLATSLIDE_OBJECT_VALUES(FLATSLIDE_TO_IDL)
  out.flags(static_cast<uint8_t>(0 FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_SET_BIT)));
}

std::string object_from_idl(const msg::ObjectRecord& in, ObjectRecord& out) {
  if (in.flags() & ~kObjectFlags) return "unknown object flags";
  FLATSLIDE_OBJECT_VALUES(FLATSLIDE_FROM_IDL)
  FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_GET_BIT)
  return {};
}

void state_to_idl(const StateRecord& in, msg::StateRecord& out) {
  FLATSLIDE_STATE_VALUES(FLATSLIDE_TO_IDL)
  out.objects().resize(in.objects.size());
  for (std::size_t i = 0; i < in.objects.size(); ++i) object_to_idl(in.objects[i], out.objects()[i]);
}

std::string state_from_idl(const msg::StateRecord& in, StateRecord& out) {
  FLATSLIDE_STATE_VALUES(FLATSLIDE_FROM_IDL)
  out.objects.resize(in.objects().size());
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    std::string e = object_from_idl(in.objects()[i], out.objects[i]);
    if (!e.empty()) return "objects[" + std::to_string(i) + "]: " + e;
  }
  return {};
}

void values_to_idl(const Transition& in, msg::Transition& out) {
  FLATSLIDE_TRANSITION_VALUES(FLATSLIDE_TO_IDL)
  out.flags(static_cast<uint8_t>(0 FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_SET_BIT)));
}

std::string values_from_idl(const msg::Transition& in, Transition& out) {
  if (in.flags() & ~kTransitionFlags) return "unknown transition flags";
  FLATSLIDE_TRANSITION_VALUES(FLATSLIDE_FROM_IDL)
  FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_GET_BIT)
  return {};
}

#undef FLATSLIDE_TO_IDL
#undef FLATSLIDE_FROM_IDL
#undef FLATSLIDE_BIT
#undef FLATSLIDE_MASK
#undef FLATSLIDE_SET_BIT
#undef FLATSLIDE_GET_BIT

}  // namespace

void to_idl(const Transition& in, msg::Transition& out) {
  state_to_idl(in.state, out.state());
  state_to_idl(in.next, out.next());
  values_to_idl(in, out);
}

std::string from_idl(const msg::Transition& in, Transition& out) {
  if (std::string e = state_from_idl(in.state(), out.state); !e.empty()) return "state." + e;
  if (std::string e = state_from_idl(in.next(), out.next); !e.empty()) return "next." + e;
  return values_from_idl(in, out);
}

}  // namespace flatslide::transport
