// Hand-made transitions for the replay tests.
#pragma once

#include <cstdint>

#include "flatslide/transition.h"

namespace flatslide::testing {

// A valid 1-step transition of `objects` squares; the episode id tells
// transitions apart, and object 0's x encodes it too.
inline Transition make_transition(uint64_t episode_id, int objects = 1) {
  Transition t;
  for (int i = 0; i < objects; ++i) {
    ObjectRecord o;
    o.shape = {ShapeKind::kRectangle, 0.06, 0.05, 0.015};
    o.pose = {-0.15 + 0.01 * i, 0.001 * static_cast<double>(episode_id % 100), 0.1};
    o.z = 0.0075;
    o.target = i == 0;
    t.state.objects.push_back(o);
  }
  t.next = t.state;
  t.next.objects[0].pose.x += 0.02;
  t.action.chosen = {0, 0.02, 0.0};
  t.action.executed_distance = 0.02;
  t.action.executed = true;
  t.reward.total = -1;
  t.reward.sparse = -1;
  t.n_step_return = -1;
  t.discount = 0.95;
  t.episode_id = episode_id;
  return t;
}

// A valid press transition whose every field holds its own non-default
// value, written out by hand (not from transition_fields.h, so a field the
// definition lacks still differs after a round trip). Every bool is set
// except terminal (it excludes truncated and a non-zero discount): see
// with_terminal().
inline Transition every_field_transition() {
  Transition t;
  t.state.table.size_x = 0.41;
  t.state.table.size_y = 0.33;
  t.state.table.graspable = {true, false, true, false};
  ObjectRecord a;
  a.shape = {ShapeKind::kTrapezoid, 0.051, 0.042, 0.013};
  a.pose = {-0.101, 0.072, 0.31};
  a.z = 0.0065;
  a.tilt = 0.021;
  a.fell = true;
  a.target = true;
  ObjectRecord b;
  b.shape = {ShapeKind::kTriangleRight, 0.053, 0.044, 0.017};
  b.pose = {0.103, -0.074, -1.33};
  b.z = 0.0085;
  b.tilt = 0.023;
  t.state.objects = {a, b};
  t.next = t.state;
  t.next.objects[0].pose = {-0.091, 0.082, 0.35};
  t.next.objects[0].z = -0.25;
  t.next.objects[0].tilt = 1.1;
  t.next.objects[1].pose = {0.113, -0.064, -1.23};
  t.next.objects[1].z = 0.0086;
  t.next.objects[1].tilt = 0.024;
  t.next.objects[1].fell = true;
  t.action.chosen = {1, 0.071, 0.62};
  t.action.executed_distance = 0.066;
  t.action.executed = true;
  t.action.is_press = true;
  t.action.press = {{0.031, -0.027}, 0.077, -2.14};
  t.reward.total = -1.75;
  t.reward.sparse = -1;
  t.reward.fall = -0.5;
  t.reward.shaping = 0.125;
  t.reward.extra = 0.375;
  t.reward.newly_graspable = 2;
  t.n_steps = 3;
  t.n_step_return = -2.5;
  t.discount = 0.857375;
  t.truncated = true;
  t.episode_id = 0x123456789abcdef0ull;
  t.step = 17;
  t.actor_id = 5;
  t.from_demo_state = true;
  return t;
}

// every_field_transition() ended by success instead: terminal, discount 0.
inline Transition with_terminal(Transition t) {
  t.terminal = true;
  t.truncated = false;
  t.discount = 0;
  return t;
}

}  // namespace flatslide::testing
