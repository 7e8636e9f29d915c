#include "flatslide/transition.h"

#include <stdexcept>

namespace flatslide {

StateRecord make_state(const Scene& scene, const std::vector<ObjectState>& states) {
  if (scene.objects.size() != states.size()) {
    throw std::invalid_argument("make_state: scene has " + std::to_string(scene.objects.size()) +
                                " objects, states " + std::to_string(states.size()));
  }
  StateRecord out;
  out.table = scene.table;
  out.objects.resize(states.size());
  for (size_t i = 0; i < states.size(); ++i) {
    ObjectRecord& o = out.objects[i];
    o.shape = scene.objects[i].shape;
    o.target = scene.objects[i].target;
    o.pose = states[i].pose;
    o.z = states[i].z;
    o.tilt = states[i].tilt;
    o.fell = states[i].fell;
  }
  return out;
}

Scene to_scene(const StateRecord& state) {
  Scene scene;
  scene.table = state.table;
  scene.objects.resize(state.objects.size());
  for (size_t i = 0; i < state.objects.size(); ++i) {
    scene.objects[i].shape = state.objects[i].shape;
    scene.objects[i].pose = state.objects[i].pose;
    scene.objects[i].target = state.objects[i].target;
  }
  return scene;
}

std::vector<ObjectState> states(const StateRecord& state) {
  std::vector<ObjectState> out(state.objects.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const ObjectRecord& o = state.objects[i];
    out[i] = ObjectState{o.pose, o.z, o.tilt, o.fell};
  }
  return out;
}

namespace {

bool same(const ShapeSpec& a, const ShapeSpec& b) {
  return a.kind == b.kind && a.size_a == b.size_a && a.size_b == b.size_b &&
         a.thickness == b.thickness;
}
bool same(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }
bool same(const TableSpec& a, const TableSpec& b) {
  return a.size_x == b.size_x && a.size_y == b.size_y && a.graspable == b.graspable;
}
bool same(const ActionRecord& a, const ActionRecord& b) {
  return a.chosen.object == b.chosen.object && a.chosen.distance == b.chosen.distance &&
         a.chosen.angle == b.chosen.angle && a.executed_distance == b.executed_distance &&
         a.executed == b.executed && a.is_press == b.is_press &&
         a.press.point.x == b.press.point.x && a.press.point.y == b.press.point.y &&
         a.press.distance == b.press.distance && a.press.angle == b.press.angle;
}
bool same(const StepReward& a, const StepReward& b) {
  return a.total == b.total && a.sparse == b.sparse && a.fall == b.fall &&
         a.shaping == b.shaping && a.extra == b.extra && a.newly_graspable == b.newly_graspable;
}

}  // namespace

bool operator==(const ObjectRecord& a, const ObjectRecord& b) {
  return same(a.shape, b.shape) && same(a.pose, b.pose) && a.z == b.z && a.tilt == b.tilt &&
         a.fell == b.fell && a.target == b.target;
}

bool operator==(const StateRecord& a, const StateRecord& b) {
  return same(a.table, b.table) && a.objects == b.objects;
}

bool operator==(const Transition& a, const Transition& b) {
  return a.state == b.state && same(a.action, b.action) && same(a.reward, b.reward) &&
         a.next == b.next && a.n_steps == b.n_steps && a.n_step_return == b.n_step_return &&
         a.discount == b.discount && a.terminal == b.terminal && a.truncated == b.truncated &&
         a.episode_id == b.episode_id && a.step == b.step && a.actor_id == b.actor_id &&
         a.from_demo_state == b.from_demo_state;
}

}  // namespace flatslide
