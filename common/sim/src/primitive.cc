// The sliding primitive: approach, press, drag, lift, settle.
#include <array>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "flatslide/slide_plan.h"
#include "sim_impl.h"

namespace flatslide {

namespace {

constexpr double kApproachGap = 0.003;  // m, pad bottom above the top at approach
constexpr double kPressSink = 0.01;     // m, pad reference below the top
constexpr double kDescendTime = 0.02;   // s, before the press hold starts
constexpr double kLiftClearance = 0.005;  // m, pad bottom above the top to park
constexpr double kLiftCap = 0.2;        // s

// Trapezoidal speed profile over distance d (m): position and speed at t.
struct Profile {
  double d, v, a, t_acc, t_total;
  Profile(double distance, double speed, double accel) : d(distance), v(speed), a(accel) {
    if (d >= v * v / a) {
      t_acc = v / a;
      t_total = 2 * t_acc + (d - v * v / a) / v;
    } else {
      v = std::sqrt(d * a);
      t_acc = v / a;
      t_total = 2 * t_acc;
    }
  }
  double position(double t) const {
    if (t <= 0) return 0;
    if (t >= t_total) return d;
    if (t < t_acc) return 0.5 * a * t * t;
    if (t > t_total - t_acc) {
      const double r = t_total - t;
      return d - 0.5 * a * r * r;
    }
    return 0.5 * a * t_acc * t_acc + v * (t - t_acc);
  }
  double speed(double t) const {
    if (t <= 0 || t >= t_total) return 0;
    if (t < t_acc) return a * t;
    if (t > t_total - t_acc) return a * (t_total - t);
    return v;
  }
};

const char* warning_text(int kind) {
  switch (kind) {
    case mjWARN_INERTIA: return "singular inertia";
    case mjWARN_CONTACTFULL: return "contact buffer full (raise physics.nconmax)";
    case mjWARN_CNSTRFULL: return "constraint buffer full (raise physics.njmax)";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad number in qpos (instability)";
    case mjWARN_BADQVEL: return "bad number in qvel (instability)";
    case mjWARN_BADQACC: return "bad number in qacc (instability)";
    case mjWARN_BADCTRL: return "bad number in ctrl";
    default: return "unknown warning";
  }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

// Runs the physics of one primitive from a validated start; fills `report`.
static void run_phases(Simulator::Impl& s, Vec2 start, Vec2 dir, double top,
                       PrimitiveReport& report) {
  std::array<int, mjNWARNING> before{};
  for (int k = 0; k < mjNWARNING; ++k) before[k] = s.warning_count(k);
  const PusherConfig& p = s.config.pusher;
  const double dt = s.model->opt.timestep;
  const double pad_half = p.pad_height / 2;
  int steps = 0;
  s.solver_iterations = 0;
  s.max_contacts = 0;
  s.contact_sum = 0;

  // Approach: the arm moves in free space above the clutter; kinematic.
  s.data->qpos[s.pusher_qpos[0]] = start.x;
  s.data->qpos[s.pusher_qpos[1]] = start.y;
  s.data->qpos[s.pusher_qpos[2]] = top + pad_half + kApproachGap;
  for (int a = 0; a < 3; ++a) s.data->qvel[s.pusher_dof[a]] = 0;
  s.pad = {start, {}, top + pad_half - kPressSink};
  s.pressed = report.pressed_object;
  s.sleep_all_but(report.pressed_object);

  // Press: descend until the force saturates, then hold.
  const int press_steps = static_cast<int>(std::ceil((kDescendTime + p.hold_time) / dt));
  for (int i = 0; i < press_steps; ++i, ++steps) s.step();

  // Drag along the trapezoidal profile, then hold at the end.
  const Profile profile(report.executed_distance, p.drag_speed, p.drag_accel);
  const int drag_steps = static_cast<int>(std::ceil(profile.t_total / dt));
  for (int i = 1; i <= drag_steps; ++i, ++steps) {
    const double t = i * dt;
    s.pad.xy = start + profile.position(t) * dir;
    s.pad.velocity = profile.speed(t) * dir;
    s.step();
  }
  s.pad.xy = report.path_end;
  s.pad.velocity = {};
  const int hold_steps = static_cast<int>(std::ceil(p.hold_time / dt));
  for (int i = 0; i < hold_steps; ++i, ++steps) s.step();

  // Lift until the pad clears the top, then park it out of the scene.
  s.pad.z = top + pad_half + 0.05;
  const int lift_cap = static_cast<int>(std::ceil(kLiftCap / dt));
  for (int i = 0; i < lift_cap; ++i, ++steps) {
    if (s.data->qpos[s.pusher_qpos[2]] - pad_half > top + kLiftClearance) break;
    s.step();
  }
  s.park_pad();
  s.pressed = -1;
  steps += s.settle();
  s.wake_all();
  s.freeze_fallen();

  report.mj_steps = steps;
  report.mean_solver_iterations = steps > 0 ? double(s.solver_iterations) / steps : 0;
  report.max_contacts = s.max_contacts;
  report.mean_contacts = steps > 0 ? double(s.contact_sum) / steps : 0;
  for (int k = 0; k < mjNWARNING; ++k) {
    const int raised = s.warning_count(k) - before[k];
    if (raised > 0) report.warnings.push_back(std::string(warning_text(k)) + " x" +
                                              std::to_string(raised));
  }
  report.unstable = s.warning_count(mjWARN_BADQACC) > before[mjWARN_BADQACC] ||
                    s.warning_count(mjWARN_BADQVEL) > before[mjWARN_BADQVEL] ||
                    s.warning_count(mjWARN_BADQPOS) > before[mjWARN_BADQPOS];
}

// The pad's path as plan_drag (slide_plan.h) plans it, copied into `report`.
// Returns false (with the reason) when the start itself is out of reach.
static bool plan_path(const Simulator::Impl& s, int mover, Vec2 start, double distance,
                      double angle, PrimitiveReport& report) {
  std::vector<ObjectState> states(s.scene.objects.size());
  for (size_t i = 0; i < states.size(); ++i) {
    states[i] = s.object_state(static_cast<int>(i));
    states[i].fell = states[i].fell || s.frozen[i];
  }
  const SlidePlan plan = plan_drag(s.scene, states, s.config.workspace, s.config.primitive,
                                   mover, start, distance, angle);
  if (!plan.ok) {
    report.rejected_reason = plan.rejected_reason;
    return false;
  }
  report.executed_distance = plan.distance;
  report.clipped = plan.clipped;
  report.table_clipped = plan.table_clipped;
  report.shove_clipped = plan.shove_clipped;
  report.path_start = plan.start;
  report.path_end = plan.end;
  return true;
}

PrimitiveReport Simulator::slide(const SlideAction& a) {
  PrimitiveReport report;
  Impl& s = *impl_;
  if (a.object < 0 || a.object >= object_count()) {
    report.rejected_reason = "object index " + std::to_string(a.object) + " out of range";
    return report;
  }
  if (!finite(a.distance) || !finite(a.angle)) {
    report.rejected_reason = "non-finite distance or angle";
    return report;
  }
  const ObjectState st = s.object_state(a.object);
  if (st.fell || s.frozen[a.object]) {
    report.rejected_reason = "object " + std::to_string(a.object) + " has fallen";
    return report;
  }
  if (!plan_path(s, a.object, {st.pose.x, st.pose.y}, a.distance, a.angle, report)) {
    return report;
  }
  report.pressed_object = a.object;
  const Vec2 dir{std::cos(a.angle), std::sin(a.angle)};
  run_phases(s, report.path_start, dir, st.z + s.slots[a.object].half_thickness, report);
  report.executed = true;
  return report;
}

PrimitiveReport Simulator::press_and_drag(const PressAction& a) {
  PrimitiveReport report;
  Impl& s = *impl_;
  if (!finite(a.point.x) || !finite(a.point.y) || !finite(a.distance) || !finite(a.angle)) {
    report.rejected_reason = "non-finite press point, distance or angle";
    return report;
  }
  // The pad lands on the highest object top under the point, else the table.
  double top = 0;
  int under = -1;
  for (int i = 0; i < object_count(); ++i) {
    if (s.frozen[i]) continue;
    const ObjectState st = s.object_state(i);
    const Polygon poly = world_footprint(s.scene.objects[i].shape, st.pose);
    const double obj_top = st.z + s.slots[i].half_thickness;
    if (inner_clearance_convex(poly, a.point) >= 0 && obj_top > top) {
      top = obj_top;
      under = i;
    }
  }
  if (!plan_path(s, under, a.point, a.distance, a.angle, report)) return report;
  report.pressed_object = under;
  const Vec2 dir{std::cos(a.angle), std::sin(a.angle)};
  run_phases(s, report.path_start, dir, top, report);
  report.executed = true;
  return report;
}

}  // namespace flatslide
