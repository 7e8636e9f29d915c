#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model_xml.h"
#include "sim_impl.h"

namespace flatslide {

using sim_internal::ObjectSlot;

namespace {
constexpr double kParkHeight = 0.3;   // m, pad centre height when idle
constexpr double kFallDepth = -0.01;  // m, COM below this height: fell
constexpr double kFallTilt = 0.3;     // rad, off the table and tilted: fell

// MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in
// the working directory. Warnings are counted in mjData::warning and reported
// per primitive (PrimitiveReport::warnings), so the handler stays quiet.
void quiet_warning(const char*) {}

double circumradius(const Polygon& poly) {
  double r = 0;
  for (const Vec2& p : poly) r = std::max(r, norm(p));
  return r;
}
}  // namespace

Simulator::Impl::Impl(const SimConfig& c, const Scene& s)
    : config(c), scene(s), model(sim_internal::load_model_from_string(
                                 sim_internal::scene_xml(c, s))) {
  mju_user_warning = quiet_warning;
  data.reset(mj_makeData(model.get()));
  if (!data) throw std::runtime_error("MuJoCo could not allocate mjData");
  index_model();
  asleep.assign(slots.size(), false);
  frozen.assign(slots.size(), false);
  at_edge.assign(slots.size(), true);
  shapes.assign(slots.size(), Polygon{});
  bounds.assign(slots.size(), Rect{});
  still_steps.assign(slots.size(), 0);
  park_pad();
  refresh_bounds();
  update_table_contacts();
  mj_forward(model.get(), data.get());
}

void Simulator::Impl::index_model() {
  const mjModel* m = model.get();
  const char* joints[3] = {"pusher_x", "pusher_y", "pusher_z"};
  for (int a = 0; a < 3; ++a) {
    const int j = mj_name2id(m, mjOBJ_JOINT, joints[a]);
    pusher_qpos[a] = m->jnt_qposadr[j];
    pusher_dof[a] = m->jnt_dofadr[j];
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectSlot slot;
    const std::string name = sim_internal::object_body_name(static_cast<int>(i));
    slot.body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    const int joint = m->body_jntadr[slot.body];
    slot.qpos = m->jnt_qposadr[joint];
    slot.dof = m->jnt_dofadr[joint];
    slot.geom_begin = m->body_geomadr[slot.body];
    slot.geom_end = slot.geom_begin + m->body_geomnum[slot.body];
    for (int g = slot.geom_begin; g < slot.geom_end; ++g) {
      slot.contype.push_back(m->geom_contype[g]);
      slot.contype_inner.push_back(sim_internal::inner_contype(m->geom_group[g],
                                                               m->geom_contype[g]));
      slot.conaffinity.push_back(m->geom_conaffinity[g]);
    }
    slot.mass = m->body_mass[slot.body];
    slot.radius = circumradius(footprint(scene.objects[i].shape));
    slot.half_thickness = scene.objects[i].shape.thickness / 2;
    slots.push_back(std::move(slot));
  }
}

Vec2 Simulator::Impl::object_xy(int i) const {
  const double* q = data->qpos + slots[i].qpos;
  return {q[0], q[1]};
}

ObjectState Simulator::Impl::object_state(int i) const {
  const double* q = data->qpos + slots[i].qpos;
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  ObjectState s;
  s.pose = {q[0], q[1], std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
  s.z = q[2];
  s.tilt = std::acos(std::clamp(1 - 2 * (x * x + y * y), -1.0, 1.0));
  const bool on_table = scene.table.rect().contains({q[0], q[1]});
  s.fell = s.z < kFallDepth || (!on_table && s.tilt > kFallTilt);
  return s;
}

double Simulator::Impl::object_speed(int i) const {
  const double* v = data->qvel + slots[i].dof;
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double Simulator::Impl::object_spin(int i) const {
  const double* v = data->qvel + slots[i].dof + 3;
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void Simulator::Impl::step() {
  const PusherConfig& p = config.pusher;
  const double* q = data->qpos;
  double* f = data->qfrc_applied;
  f[pusher_dof[0]] = p.kp * (pad.xy.x - q[pusher_qpos[0]]) + p.damping * pad.velocity.x;
  f[pusher_dof[1]] = p.kp * (pad.xy.y - q[pusher_qpos[1]]) + p.damping * pad.velocity.y;
  // z: stiffness saturating at the press force 1 cm from the reference,
  // plus gravity compensation (MuJoCo 2.2 has no gravcomp).
  const double kz = p.press_force / 0.01;
  const double fz = std::clamp(kz * (pad.z - q[pusher_qpos[2]]), -p.press_force, p.press_force);
  f[pusher_dof[2]] = fz - model->opt.gravity[2] * sim_internal::kPusherMass;
  mj_step(model.get(), data.get());
  solver_iterations += data->solver_iter;
  max_contacts = std::max(max_contacts, data->ncon);
  contact_sum += data->ncon;
  if (config.physics.sleep_far_objects || config.physics.vertex_table_contacts) refresh_bounds();
  sleep_resting();
  wake_touched();
  freeze_fallen();
  update_table_contacts();
}

int Simulator::Impl::settle() {
  const PusherConfig& p = config.pusher;
  const double dt = model->opt.timestep;
  const int cap = static_cast<int>(std::ceil(p.settle_cap / dt));
  const int needed = std::max(1, static_cast<int>(std::ceil(p.settle_hold / dt)));
  int still = 0;
  int steps = 0;
  while (steps < cap && still < needed) {
    step();
    ++steps;
    bool all_still = true;
    for (size_t i = 0; i < slots.size() && all_still; ++i) {
      if (asleep[i] || frozen[i]) continue;
      const int k = static_cast<int>(i);
      all_still = object_speed(k) < p.settle_speed && object_spin(k) < p.settle_spin;
    }
    still = all_still ? still + 1 : 0;
  }
  return steps;
}

void Simulator::Impl::park_pad() {
  pad = {};
  pad.z = kParkHeight;
  data->qpos[pusher_qpos[0]] = 0;
  data->qpos[pusher_qpos[1]] = 0;
  data->qpos[pusher_qpos[2]] = kParkHeight;
  for (int a = 0; a < 3; ++a) data->qvel[pusher_dof[a]] = 0;
}

Simulator::Simulator(const SimConfig& config, const Scene& scene)
    : impl_(std::make_unique<Impl>(config, scene)) {
  impl_->settle();
}

Simulator::Simulator(const SimConfig& config, const SimState& state)
    : impl_(std::make_unique<Impl>(config, state.scene)) {
  restore(state);
}

Simulator::~Simulator() = default;

const Scene& Simulator::scene() const { return impl_->scene; }
const SimConfig& Simulator::config() const { return impl_->config; }
int Simulator::object_count() const { return static_cast<int>(impl_->slots.size()); }
double Simulator::time() const { return impl_->data->time; }

std::vector<ObjectState> Simulator::object_states() const {
  std::vector<ObjectState> out;
  for (int i = 0; i < object_count(); ++i) out.push_back(impl_->object_state(i));
  return out;
}

SimState Simulator::save() const {
  const mjModel* m = impl_->model.get();
  const mjData* d = impl_->data.get();
  SimState s;
  s.scene = impl_->scene;
  s.time = d->time;
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  s.qvel.assign(d->qvel, d->qvel + m->nv);
  s.qacc_warmstart.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  return s;
}

void Simulator::restore(const SimState& s) {
  const mjModel* m = impl_->model.get();
  mjData* d = impl_->data.get();
  if (static_cast<int>(s.qpos.size()) != m->nq || static_cast<int>(s.qvel.size()) != m->nv ||
      static_cast<int>(s.qacc_warmstart.size()) != m->nv) {
    throw std::invalid_argument("SimState sizes do not match this scene's model");
  }
  mj_resetData(m, d);
  auto copy_state = [&] {
    d->time = s.time;
    std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
    std::copy(s.qvel.begin(), s.qvel.end(), d->qvel);
    std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), d->qacc_warmstart);
  };
  copy_state();
  impl_->frozen.assign(impl_->slots.size(), false);
  impl_->wake_all();
  impl_->freeze_fallen();
  impl_->refresh_bounds();
  impl_->update_table_contacts();
  // States are saved between primitives, with the pad parked: only the
  // pad's reference needs resetting, its joints come from the state.
  impl_->pad = {};
  impl_->pad.z = impl_->data->qpos[impl_->pusher_qpos[2]];
  // mj_forward normalises quaternions in qpos and rewrites qacc_warmstart;
  // copy the saved values back so the next step starts exactly as saved.
  mj_forward(m, d);
  copy_state();
}

}  // namespace flatslide
