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

}  // namespace flatslide::testing
