// The one definition of a Transition's scalar fields, used by every encoding
// of it: the replay snapshot (common/replay/src/snapshot.cc) and the DDS
// conversion (common/transport/src/convert_state.cc). A field listed here is
// written and read by both; the DDS side calls the IDL accessor of the
// field's name (and checks its type), so idl/flatslide.idl must declare it.
//
// Each list is an X-macro. Value entries are X(name, member): `name` is the
// stable name (the IDL member, and what a snapshot read error names),
// `member` the path inside the record (o.member). Flag entries are
// X(octet, bit, member): a bool that the IDL packs as bit msg::bit of its
// octet `octet` (a snapshot stores each as a u8).
//
// The records (StateRecord::objects, Transition::state and next) are nested
// by the encoders themselves: objects is a sequence of ObjectRecord, state
// and next are StateRecords.
//
// Adding a member to one of the structs below: add it to a list here and to
// the IDL. The static_asserts at the end count each struct's members, so a
// member that is in a struct but not here fails the build; snapshot.cc holds
// a fingerprint of these lists that asks for a new snapshot version.
#pragma once

#include <cstddef>

#include "flatslide/transition.h"

// ObjectRecord (table frame, metres, radians).
#define FLATSLIDE_OBJECT_VALUES(X) \
  X(shape_kind, shape.kind)        \
  X(size_a, shape.size_a)          \
  X(size_b, shape.size_b)          \
  X(thickness, shape.thickness)    \
  X(x, pose.x)                     \
  X(y, pose.y)                     \
  X(yaw, pose.yaw)                 \
  X(z, z)                          \
  X(tilt, tilt)
#define FLATSLIDE_OBJECT_FLAGS(X) \
  X(flags, OBJECT_FELL, fell)     \
  X(flags, OBJECT_TARGET, target)

// StateRecord, besides its objects. table.graspable is std::array<bool, 4>
// (indexed by Edge): a bit mask in the IDL, 4 flags in a snapshot.
#define FLATSLIDE_STATE_VALUES(X)     \
  X(table_size_x, table.size_x)      \
  X(table_size_y, table.size_y)      \
  X(table_graspable, table.graspable)

// Transition, besides state and next: its ActionRecord, StepReward and the
// window's figures.
#define FLATSLIDE_TRANSITION_VALUES(X)                    \
  X(action_object, action.chosen.object)                  \
  X(action_distance, action.chosen.distance)              \
  X(action_angle, action.chosen.angle)                    \
  X(action_executed_distance, action.executed_distance)   \
  X(action_executed, action.executed)                     \
  X(action_is_press, action.is_press)                     \
  X(action_press_x, action.press.point.x)                 \
  X(action_press_y, action.press.point.y)                 \
  X(action_press_distance, action.press.distance)         \
  X(action_press_angle, action.press.angle)               \
  X(reward_total, reward.total)                           \
  X(reward_sparse, reward.sparse)                         \
  X(reward_fall, reward.fall)                             \
  X(reward_shaping, reward.shaping)                       \
  X(reward_extra, reward.extra)                           \
  X(reward_newly_graspable, reward.newly_graspable)       \
  X(n_steps, n_steps)                                     \
  X(n_step_return, n_step_return)                         \
  X(discount, discount)                                   \
  X(episode_id, episode_id)                               \
  X(step, step)                                           \
  X(actor_id, actor_id)
#define FLATSLIDE_TRANSITION_FLAGS(X)                  \
  X(flags, TRANSITION_TERMINAL, terminal)              \
  X(flags, TRANSITION_TRUNCATED, truncated)            \
  X(flags, TRANSITION_FROM_DEMO_STATE, from_demo_state)

namespace flatslide::fields {

// Converts to any type: T{AnyMember{}, ...} compiles for as many
// initializers as the aggregate T has direct members.
struct AnyMember {
  template <class T>
  operator T() const;  // declared only: used in unevaluated contexts
};

template <class T, class... A>
constexpr std::size_t member_count() {
  if constexpr (requires { T{A{}..., AnyMember{}}; }) {
    return member_count<T, A..., AnyMember>();
  } else {
    return sizeof...(A);
  }
}

// Every member of these structs is covered by a list above (or is a nested
// record). A failure here means a member was added or removed.
#define FLATSLIDE_MEMBERS(T, n)                                                \
  static_assert(member_count<T>() == n, "a field was added to " #T " (or one " \
                                        "removed): add it to transition_fields.h and idl/flatslide.idl")
FLATSLIDE_MEMBERS(Vec2, 2);
FLATSLIDE_MEMBERS(Pose2, 3);
FLATSLIDE_MEMBERS(ShapeSpec, 4);
FLATSLIDE_MEMBERS(TableSpec, 3);
FLATSLIDE_MEMBERS(ObjectRecord, 6);
FLATSLIDE_MEMBERS(StateRecord, 2);
FLATSLIDE_MEMBERS(SlideAction, 3);
FLATSLIDE_MEMBERS(PressAction, 3);
FLATSLIDE_MEMBERS(ActionRecord, 5);
FLATSLIDE_MEMBERS(StepReward, 6);
FLATSLIDE_MEMBERS(Transition, 13);
#undef FLATSLIDE_MEMBERS

}  // namespace flatslide::fields
