// Sleeping: objects far from the pusher's path are taken out of collision
// and gravity while a primitive runs, and woken when anything awake comes
// within PhysicsConfig::wake_distance. MuJoCo 2.2 has no sleeping of its own.
// A sleeping object has zero velocity, no contacts and no net force, so it
// stays exactly where it was.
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
    m->geom_contype[g] = sleep ? 0 : s.contype[g - s.geom_begin];
    m->geom_conaffinity[g] = sleep ? 0 : s.conaffinity[g - s.geom_begin];
  }
  double* xfrc = data->xfrc_applied + 6 * s.body;
  for (int a = 0; a < 6; ++a) xfrc[a] = 0;
  if (sleep) {
    xfrc[2] = -model->opt.gravity[2] * s.mass;
    for (int a = 0; a < 6; ++a) data->qvel[s.dof + a] = 0;
  }
  asleep[i] = sleep;
}

void Simulator::Impl::sleep_outside(Vec2 path_start, Vec2 path_end, int pressed) {
  if (!config.physics.sleep_far_objects) return;
  // Awake: the pressed object and anything whose bounding circle comes
  // within wake_distance of the capsule swept by the pressed object (or the
  // pad, when nothing is pressed) along the path.
  const double sweep_radius =
      pressed >= 0 ? slots[pressed].radius : config.pusher.pad_size * std::sqrt(0.5);
  for (size_t i = 0; i < slots.size(); ++i) {
    const int k = static_cast<int>(i);
    if (frozen[i] || k == pressed) continue;
    const double gap = point_segment_distance(object_xy(k), path_start, path_end) -
                       sweep_radius - slots[i].radius;
    set_asleep(k, gap > config.physics.wake_distance);
  }
}

void Simulator::Impl::wake_touched() {
  if (!config.physics.sleep_far_objects) return;
  const double wake = config.physics.wake_distance;
  const Vec2 pad_xy{data->qpos[pusher_qpos[0]], data->qpos[pusher_qpos[1]]};
  const double pad_radius = config.pusher.pad_size * std::sqrt(0.5);
  // Repeat until no more wake: a woken object may wake its neighbours.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t j = 0; j < slots.size(); ++j) {
      if (!asleep[j] || frozen[j]) continue;
      const Vec2 pj = object_xy(static_cast<int>(j));
      bool touch = norm(pj - pad_xy) < slots[j].radius + pad_radius + wake;
      for (size_t i = 0; i < slots.size() && !touch; ++i) {
        if (asleep[i] || frozen[i]) continue;
        touch = norm(pj - object_xy(static_cast<int>(i))) <
                slots[i].radius + slots[j].radius + wake;
      }
      if (touch) {
        set_asleep(static_cast<int>(j), false);
        changed = true;
      }
    }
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
