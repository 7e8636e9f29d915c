// Sleeping: while a primitive runs, every object but the pressed one is
// taken out of collision and gravity, and woken as soon as the footprint of
// anything awake (the pad, an awake object) comes within
// PhysicsConfig::wake_distance of its footprint; checked every step, boxes
// first, then the convex footprints (a separating-axis test, which errs
// toward waking). MuJoCo 2.2 has no sleeping of its own.
// A sleeping object has zero velocity, no contacts and no net force, so it
// stays exactly where it was.
#include <algorithm>
#include <cmath>

#include "sim_impl.h"

namespace flatslide {

namespace {
constexpr double kFrozenDepth = -0.05;  // m, COM this low: fell, leaves the sim
}  // namespace

void Simulator::Impl::set_asleep(int i, bool sleep) {
  const sim_internal::ObjectSlot& s = slots[i];
  mjModel* m = model.get();
  for (int g = s.geom_begin; g < s.geom_end; ++g) {
    m->geom_contype[g] = 0;
    m->geom_conaffinity[g] = sleep ? 0 : s.conaffinity[g - s.geom_begin];
  }
  if (!sleep) apply_contype(i);
  double* xfrc = data->xfrc_applied + 6 * s.body;
  for (int a = 0; a < 6; ++a) xfrc[a] = 0;
  if (sleep) {
    xfrc[2] = -model->opt.gravity[2] * s.mass;
    for (int a = 0; a < 6; ++a) data->qvel[s.dof + a] = 0;
  }
  asleep[i] = sleep;
  still_steps[i] = 0;
}

Polygon Simulator::Impl::current_footprint(int i) const {
  return world_footprint(scene.objects[i].shape, object_state(i).pose);
}

Rect Simulator::Impl::pad_bounds() const {
  const Vec2 c{data->qpos[pusher_qpos[0]], data->qpos[pusher_qpos[1]]};
  const double h = config.pusher.pad_size / 2;
  return {c.x - h, c.x + h, c.y - h, c.y + h};
}

void Simulator::Impl::refresh_bounds() {
  for (size_t i = 0; i < slots.size(); ++i) {
    if (asleep[i] || frozen[i]) continue;
    shapes[i] = current_footprint(static_cast<int>(i));
    bounds[i] = bounding_rect(shapes[i]);
  }
}

bool Simulator::Impl::near_awake(const Rect& box, const Polygon& shape, size_t k) const {
  const double wake = config.physics.wake_distance;
  if (!rects_overlap(box, awake_bounds[k], wake)) return false;
  return awake_shapes[k] == nullptr || convex_overlap(shape, *awake_shapes[k], wake);
}

void Simulator::Impl::sleep_all_but(int pressed) {
  if (!config.physics.sleep_far_objects) return;
  refresh_bounds();
  for (size_t i = 0; i < slots.size(); ++i) {
    const int k = static_cast<int>(i);
    if (frozen[i] || k == pressed) continue;
    set_asleep(k, true);
  }
  wake_touched();
}

void Simulator::Impl::wake_touched() {
  if (!config.physics.sleep_far_objects) return;
  // Everything awake: the pad (its box is its footprint) and the awake
  // objects (as of the last refresh_bounds()).
  awake_bounds.assign(1, pad_bounds());
  awake_shapes.assign(1, nullptr);
  for (size_t i = 0; i < slots.size(); ++i) {
    if (asleep[i] || frozen[i]) continue;
    awake_bounds.push_back(bounds[i]);
    awake_shapes.push_back(&shapes[i]);
  }
  // A sleeper near anything awake wakes, and may wake its own neighbours.
  for (size_t next = 0; next < awake_bounds.size(); ++next) {
    for (size_t j = 0; j < slots.size(); ++j) {
      if (!asleep[j] || frozen[j] || !near_awake(bounds[j], shapes[j], next)) continue;
      set_asleep(static_cast<int>(j), false);
      awake_bounds.push_back(bounds[j]);
      awake_shapes.push_back(&shapes[j]);
    }
  }
}

void Simulator::Impl::sleep_resting() {
  if (!config.physics.sleep_far_objects) return;
  const PusherConfig& p = config.pusher;
  const int needed =
      std::max(1, static_cast<int>(std::ceil(p.settle_hold / model->opt.timestep)));
  // What moves: the pad and awake objects not yet still.
  awake_bounds.assign(1, pad_bounds());
  awake_shapes.assign(1, nullptr);
  for (size_t i = 0; i < slots.size(); ++i) {
    if (asleep[i] || frozen[i]) continue;
    const int k = static_cast<int>(i);
    const bool still = object_speed(k) < p.settle_speed && object_spin(k) < p.settle_spin;
    still_steps[i] = still ? still_steps[i] + 1 : 0;
    if (still_steps[i] < needed || k == pressed) {
      awake_bounds.push_back(bounds[i]);
      awake_shapes.push_back(&shapes[i]);
    }
  }
  // An awake object that has been still long enough, away from anything that
  // moves, goes back to sleep.
  for (size_t i = 0; i < slots.size(); ++i) {
    const int k = static_cast<int>(i);
    if (asleep[i] || frozen[i] || k == pressed || still_steps[i] < needed) continue;
    bool near_motion = false;
    for (size_t m = 0; m < awake_bounds.size() && !near_motion; ++m) {
      near_motion = near_awake(bounds[i], shapes[i], m);
    }
    if (!near_motion) set_asleep(k, true);
  }
}

void Simulator::Impl::wake_all() {
  for (size_t i = 0; i < slots.size(); ++i) {
    if (!frozen[i]) set_asleep(static_cast<int>(i), false);
  }
}

void Simulator::Impl::freeze_fallen() {
  for (size_t i = 0; i < slots.size(); ++i) {
    if (frozen[i] || data->qpos[slots[i].qpos + 2] > kFrozenDepth) continue;
    set_asleep(static_cast<int>(i), true);
    frozen[i] = true;
  }
}

}  // namespace flatslide
