// Transitions (states, objects, action, reward) between protocol and IDL form.
#include <string>

#include "convert.h"

namespace flatslide::transport {
namespace {

uint8_t object_flags(const ObjectRecord& o) {
  return static_cast<uint8_t>((o.fell ? msg::OBJECT_FELL : 0) | (o.target ? msg::OBJECT_TARGET : 0));
}

void object_to_idl(const ObjectRecord& in, msg::ObjectRecord& out) {
  out.shape_kind(static_cast<uint8_t>(in.shape.kind));
  out.size_a(in.shape.size_a);
  out.size_b(in.shape.size_b);
  out.thickness(in.shape.thickness);
  out.x(in.pose.x);
  out.y(in.pose.y);
  out.yaw(in.pose.yaw);
  out.z(in.z);
  out.tilt(in.tilt);
  out.flags(object_flags(in));
}

std::string object_from_idl(const msg::ObjectRecord& in, ObjectRecord& out) {
  if (in.shape_kind() >= kAllShapeKinds.size()) return "shape kind " + std::to_string(in.shape_kind()) + " is no shape";
  if (in.flags() & ~(msg::OBJECT_FELL | msg::OBJECT_TARGET)) return "unknown object flags";
  out.shape.kind = static_cast<ShapeKind>(in.shape_kind());
  out.shape.size_a = in.size_a();
  out.shape.size_b = in.size_b();
  out.shape.thickness = in.thickness();
  out.pose = {in.x(), in.y(), in.yaw()};
  out.z = in.z();
  out.tilt = in.tilt();
  out.fell = (in.flags() & msg::OBJECT_FELL) != 0;
  out.target = (in.flags() & msg::OBJECT_TARGET) != 0;
  return {};
}

void state_to_idl(const StateRecord& in, msg::StateRecord& out) {
  out.table_size_x(in.table.size_x);
  out.table_size_y(in.table.size_y);
  uint8_t edges = 0;
  for (std::size_t i = 0; i < in.table.graspable.size(); ++i) edges |= static_cast<uint8_t>(in.table.graspable[i] << i);
  out.table_graspable(edges);
  out.objects().resize(in.objects.size());
  for (std::size_t i = 0; i < in.objects.size(); ++i) object_to_idl(in.objects[i], out.objects()[i]);
}

std::string state_from_idl(const msg::StateRecord& in, StateRecord& out) {
  if (in.table_graspable() >= 16) return "table_graspable has bits beyond the 4 edges";
  out.table.size_x = in.table_size_x();
  out.table.size_y = in.table_size_y();
  for (std::size_t i = 0; i < out.table.graspable.size(); ++i) out.table.graspable[i] = (in.table_graspable() >> i) & 1;
  out.objects.resize(in.objects().size());
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    std::string e = object_from_idl(in.objects()[i], out.objects[i]);
    if (!e.empty()) return "objects[" + std::to_string(i) + "]: " + e;
  }
  return {};
}

void action_reward_to_idl(const Transition& in, msg::Transition& out) {
  out.action_object(in.action.chosen.object);
  out.action_distance(in.action.chosen.distance);
  out.action_angle(in.action.chosen.angle);
  out.action_executed_distance(in.action.executed_distance);
  out.action_executed(in.action.executed);
  out.reward_total(in.reward.total);
  out.reward_sparse(in.reward.sparse);
  out.reward_fall(in.reward.fall);
  out.reward_shaping(in.reward.shaping);
  out.reward_extra(in.reward.extra);
  out.reward_newly_graspable(in.reward.newly_graspable);
}

void action_reward_from_idl(const msg::Transition& in, Transition& out) {
  out.action.chosen = {in.action_object(), in.action_distance(), in.action_angle()};
  out.action.executed_distance = in.action_executed_distance();
  out.action.executed = in.action_executed();
  out.reward.total = in.reward_total();
  out.reward.sparse = in.reward_sparse();
  out.reward.fall = in.reward_fall();
  out.reward.shaping = in.reward_shaping();
  out.reward.extra = in.reward_extra();
  out.reward.newly_graspable = in.reward_newly_graspable();
}

constexpr uint8_t kTransitionFlags =
    msg::TRANSITION_TERMINAL | msg::TRANSITION_TRUNCATED | msg::TRANSITION_FROM_DEMO_STATE;

}  // namespace

void to_idl(const Transition& in, msg::Transition& out) {
  state_to_idl(in.state, out.state());
  action_reward_to_idl(in, out);
  state_to_idl(in.next, out.next());
  out.n_steps(in.n_steps);
  out.n_step_return(in.n_step_return);
  out.discount(in.discount);
  out.flags(static_cast<uint8_t>((in.terminal ? msg::TRANSITION_TERMINAL : 0) |
                                 (in.truncated ? msg::TRANSITION_TRUNCATED : 0) |
                                 (in.from_demo_state ? msg::TRANSITION_FROM_DEMO_STATE : 0)));
  out.episode_id(in.episode_id);
  out.step(in.step);
  out.actor_id(in.actor_id);
}

std::string from_idl(const msg::Transition& in, Transition& out) {
  if (std::string e = state_from_idl(in.state(), out.state); !e.empty()) return "state." + e;
  if (std::string e = state_from_idl(in.next(), out.next); !e.empty()) return "next." + e;
  if (in.flags() & ~kTransitionFlags) return "unknown transition flags";
  action_reward_from_idl(in, out);
  out.n_steps = in.n_steps();
  out.n_step_return = in.n_step_return();
  out.discount = in.discount();
  out.terminal = (in.flags() & msg::TRANSITION_TERMINAL) != 0;
  out.truncated = (in.flags() & msg::TRANSITION_TRUNCATED) != 0;
  out.from_demo_state = (in.flags() & msg::TRANSITION_FROM_DEMO_STATE) != 0;
  out.episode_id = in.episode_id();
  out.step = in.step();
  out.actor_id = in.actor_id();
  return {};
}

}  // namespace flatslide::transport
