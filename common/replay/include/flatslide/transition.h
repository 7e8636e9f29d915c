// One stored transition of the sliding task, in compact state form.
//
// The replay stores the STATE (shapes, poses, flags, the table), not rendered
// images: observations (masks, features) are computed at sample time with
// to_scene() + states() and a MaskRenderer, so the observation design can
// change without re-collecting and messages to a replay service stay small.
//
// Frames and units: the table frame of geometry.h; metres, radians.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "flatslide/reward.h"
#include "flatslide/scene.h"
#include "flatslide/sim_actions.h"
#include "flatslide/task.h"

namespace flatslide {

// Objects per state: 1 to kMaxObjects.
inline constexpr int kMaxObjects = 32;

// One object as the policy saw it.
struct ObjectRecord {
  ShapeSpec shape;
  Pose2 pose;           // table frame: centroid (m) and yaw (rad)
  double z = 0;         // m, centre of mass height above the table surface
  double tilt = 0;      // rad, body z against table z
  bool fell = false;    // fell off the table
  bool target = false;  // one of the objects to make graspable
};

// The per-state part of a transition: the table and every object, indexed
// like the env's scene (action.object indexes `objects`).
struct StateRecord {
  TableSpec table;
  std::vector<ObjectRecord> objects;
};

// The state of `scene` with the objects at `states` (shapes, targets and the
// table from the scene; poses from the states; scene poses ignored). Throws
// std::invalid_argument when the sizes differ. (From a live env:
// state_from_env, recorder.h.)
StateRecord make_state(const Scene& scene, const std::vector<ObjectState>& states);
// Back to a scene (poses from the records, default density: for observations
// and evaluate_task, not for simulation) and to the simulator's object states.
Scene to_scene(const StateRecord& state);
std::vector<ObjectState> states(const StateRecord& state);

// The action as the policy chose it and what the simulator made of it.
//
// The ArbitraryTD3 baseline acts with the press-and-drag primitive instead
// (PressAction: an arbitrary table point, d, theta). Its transitions set
// is_press, keep the policy's output in `press`, and chosen = {the object
// under the pad (PrimitiveReport::pressed_object, -1 for none), d, theta}.
// Snapshots store these fields from version 2 on (replay_buffer.h).
struct ActionRecord {
  SlideAction chosen;             // (k, d m, theta rad), as the policy output it
  double executed_distance = 0;   // m, PrimitiveReport::executed_distance
  bool executed = false;          // false: the simulator rejected it
  bool is_press = false;          // a press-and-drag primitive (ArbitraryTD3)
  PressAction press;              // its (c_x, c_y) m table frame, d m, theta rad
};

// A transition from `state` over n_steps env steps to `next`.
//
// TD target:  y = n_step_return + discount * Q'(next, pi'(next)).
//
// terminal: the episode ended inside the window by success, a fall or
// instability; the episode has no future, so discount = 0 and the target
// does not bootstrap. truncated: the episode was cut off by the step limit
// (TaskConfig::max_steps) at the window's last step; the state still has a
// future the agent did not see, so discount = gamma^n and the target DOES
// bootstrap. At most one of the two is set; neither for a mid-episode window.
struct Transition {
  StateRecord state;               // before the first step
  ActionRecord action;             // the first step's action
  StepReward reward;               // the first step's reward components
  StateRecord next;                // after the window's last step
  int n_steps = 1;                 // env steps in the window, >= 1
  double n_step_return = 0;        // sum_{i < n_steps} gamma^i reward_i.total
  double discount = 0;             // gamma^n_steps, 0 when terminal
  bool terminal = false;
  bool truncated = false;
  uint64_t episode_id = 0;
  int step = 0;                    // index of the first step in its episode, >= 0
  int actor_id = 0;                // which actor collected it, >= 0
  bool from_demo_state = false;    // the episode started from a demonstration state
};

// Empty when `t` may be stored, else a sentence naming the first bad field:
// a non-finite number anywhere; 0 or more than kMaxObjects objects; state and
// next with different object counts, shapes or target flags; an unknown shape
// kind or a non-positive size; action.chosen.object outside [0, objects)
// ([-1, objects) for a press);
// n_steps < 1; discount outside [0, 1], non-zero when terminal; terminal and
// truncated both set; step or actor_id negative.
std::string validate(const Transition& t);
std::string validate(const StateRecord& state);

// Approximate in-memory bytes of a transition: the struct plus its two object
// arrays (by size, not capacity; allocator overhead not counted). The byte
// cap of a ReplayBuffer is accounted with this.
inline std::size_t approx_bytes(std::size_t state_objects, std::size_t next_objects) {
  return sizeof(Transition) + (state_objects + next_objects) * sizeof(ObjectRecord);
}
inline std::size_t approx_bytes(const Transition& t) {
  return approx_bytes(t.state.objects.size(), t.next.objects.size());
}
// The largest approx_bytes() of a valid transition (kMaxObjects objects).
inline constexpr std::size_t max_transition_bytes() {
  return sizeof(Transition) + 2 * kMaxObjects * sizeof(ObjectRecord);
}

bool operator==(const ObjectRecord& a, const ObjectRecord& b);
bool operator==(const StateRecord& a, const StateRecord& b);
// Field by field, doubles compared exactly (snapshot round trips are bit exact).
bool operator==(const Transition& a, const Transition& b);

}  // namespace flatslide
