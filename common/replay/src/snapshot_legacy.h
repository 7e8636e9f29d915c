// Readers of the snapshot versions 1 and 2 (replay_buffer.h), written before
// transition_fields.h: their layouts are frozen here, field by field, so
// that older snapshots (and demonstration files) stay loadable whatever the
// current layout becomes. Fields they lack keep their defaults: reward.fall
// and reward.shaping (never stored there) and, in version 1, the press
// fields. Internal to snapshot.cc.
#pragma once

#include <cstdint>
#include <string>

#include "binary_io.h"
#include "flatslide/transition.h"

namespace flatslide::replay_io::legacy {

inline constexpr uint32_t kVersionPlain = 1;
// Version 2: every record ends with u8 is_press and, when set, 4 x f64
// press (point.x, point.y, distance, angle).
inline constexpr uint32_t kVersionPress = 2;

inline void read_state(Reader& r, StateRecord& s) {
  s.table.size_x = r.f64("table size");
  s.table.size_y = r.f64("table size");
  for (bool& g : s.table.graspable) g = r.flag("table graspable flags");
  const uint32_t n = r.u32("object count");
  if (n > static_cast<uint32_t>(kMaxObjects)) {
    throw SnapshotError("replay snapshot: a state has " + std::to_string(n) + " objects (at most " +
                        std::to_string(kMaxObjects) + ")");
  }
  s.objects.resize(n);
  for (ObjectRecord& o : s.objects) {
    o.shape.kind = static_cast<ShapeKind>(r.i32("shape kind"));
    o.shape.size_a = r.f64("shape");
    o.shape.size_b = r.f64("shape");
    o.shape.thickness = r.f64("shape");
    o.pose.x = r.f64("pose");
    o.pose.y = r.f64("pose");
    o.pose.yaw = r.f64("pose");
    o.z = r.f64("object z");
    o.tilt = r.f64("object tilt");
    o.fell = r.flag("object fell flag");
    o.target = r.flag("object target flag");
  }
}

inline void read_press(Reader& r, ActionRecord& a) {
  a.is_press = r.flag("press flag");
  if (!a.is_press) return;
  a.press.point.x = r.f64("press");
  a.press.point.y = r.f64("press");
  a.press.distance = r.f64("press");
  a.press.angle = r.f64("press");
}

// `version` is kVersionPlain or kVersionPress.
inline void read_transition(Reader& r, Transition& t, uint32_t version) {
  read_state(r, t.state);
  t.action.chosen.object = r.i32("action");
  t.action.chosen.distance = r.f64("action");
  t.action.chosen.angle = r.f64("action");
  t.action.executed_distance = r.f64("action");
  t.action.executed = r.flag("action executed flag");
  t.reward.total = r.f64("reward");
  t.reward.sparse = r.f64("reward");
  t.reward.extra = r.f64("reward");
  t.reward.newly_graspable = r.i32("reward");
  read_state(r, t.next);
  t.n_steps = r.i32("n_steps");
  t.n_step_return = r.f64("n_step_return");
  t.discount = r.f64("discount");
  t.terminal = r.flag("terminal flag");
  t.truncated = r.flag("truncated flag");
  t.episode_id = r.u64("episode id");
  t.step = r.i32("step");
  t.actor_id = r.i32("actor id");
  t.from_demo_state = r.flag("from_demo_state flag");
  if (version >= kVersionPress) read_press(r, t.action);
}

}  // namespace flatslide::replay_io::legacy
