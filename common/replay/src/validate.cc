// validate(Transition): the replay's gate against bad data.
#include <cmath>
#include <string>

#include "flatslide/transition.h"

namespace flatslide {
namespace {

// "<name> is <value>" when not finite, else empty.
std::string finite(const std::string& name, double v) {
  return std::isfinite(v) ? std::string() : name + " is " + std::to_string(v);
}

std::string check_shape(const std::string& name, const ShapeSpec& s) {
  const int kind = static_cast<int>(s.kind);
  if (kind < 0 || kind >= static_cast<int>(kAllShapeKinds.size())) {
    return name + ".kind " + std::to_string(kind) + " is no shape";
  }
  const double sizes[] = {s.size_a, s.size_b, s.thickness};
  const char* names[] = {".size_a", ".size_b", ".thickness"};
  for (int i = 0; i < 3; ++i) {
    if (std::string e = finite(name + names[i], sizes[i]); !e.empty()) return e;
    if (sizes[i] <= 0) return name + names[i] + " " + std::to_string(sizes[i]) + " is not positive";
  }
  return {};
}

std::string check_object(const std::string& name, const ObjectRecord& o) {
  if (std::string e = check_shape(name + ".shape", o.shape); !e.empty()) return e;
  const double values[] = {o.pose.x, o.pose.y, o.pose.yaw, o.z, o.tilt};
  const char* names[] = {".pose.x", ".pose.y", ".pose.yaw", ".z", ".tilt"};
  for (int i = 0; i < 5; ++i) {
    if (std::string e = finite(name + names[i], values[i]); !e.empty()) return e;
  }
  return {};
}

std::string check_state(const std::string& name, const StateRecord& s) {
  const size_t n = s.objects.size();
  if (n == 0 || n > static_cast<size_t>(kMaxObjects)) {
    return name + " has " + std::to_string(n) + " objects (1 to " + std::to_string(kMaxObjects) +
           " allowed)";
  }
  if (!std::isfinite(s.table.size_x) || !std::isfinite(s.table.size_y) || s.table.size_x <= 0 ||
      s.table.size_y <= 0) {
    return name + ".table size " + std::to_string(s.table.size_x) + " x " +
           std::to_string(s.table.size_y) + " is not finite and positive";
  }
  for (size_t i = 0; i < n; ++i) {
    const std::string e = check_object(name + ".objects[" + std::to_string(i) + "]", s.objects[i]);
    if (!e.empty()) return e;
  }
  return {};
}

// state and next describe the same objects on the same table.
std::string check_same_objects(const StateRecord& a, const StateRecord& b) {
  if (a.objects.size() != b.objects.size()) {
    return "next has " + std::to_string(b.objects.size()) + " objects, state " +
           std::to_string(a.objects.size());
  }
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectRecord& x = a.objects[i];
    const ObjectRecord& y = b.objects[i];
    if (x.shape.kind != y.shape.kind || x.shape.size_a != y.shape.size_a ||
        x.shape.size_b != y.shape.size_b || x.shape.thickness != y.shape.thickness ||
        x.target != y.target) {
      return "next.objects[" + std::to_string(i) + "] has another shape or target flag than state's";
    }
  }
  if (a.table.size_x != b.table.size_x || a.table.size_y != b.table.size_y ||
      a.table.graspable != b.table.graspable) {
    return "next.table differs from state.table";
  }
  return {};
}

std::string check_action(const ActionRecord& a, size_t objects) {
  const int lowest = a.is_press ? -1 : 0;  // a press may hit no object
  if (a.chosen.object < lowest || static_cast<int64_t>(a.chosen.object) >=
                                      static_cast<int64_t>(objects)) {
    return "action.chosen.object " + std::to_string(a.chosen.object) + " is outside [" +
           std::to_string(lowest) + ", " + std::to_string(objects) + ")";
  }
  const double values[] = {a.chosen.distance, a.chosen.angle, a.executed_distance,
                           a.press.point.x, a.press.point.y, a.press.distance, a.press.angle};
  const char* names[] = {"action.chosen.distance", "action.chosen.angle",
                         "action.executed_distance", "action.press.point.x",
                         "action.press.point.y", "action.press.distance", "action.press.angle"};
  for (int i = 0; i < 7; ++i) {
    if (std::string e = finite(names[i], values[i]); !e.empty()) return e;
  }
  return {};
}

std::string check_returns(const Transition& t) {
  const double values[] = {t.reward.total, t.reward.sparse, t.reward.fall, t.reward.shaping,
                           t.reward.extra, t.n_step_return, t.discount};
  const char* names[] = {"reward.total", "reward.sparse", "reward.fall", "reward.shaping",
                         "reward.extra", "n_step_return", "discount"};
  for (int i = 0; i < 7; ++i) {
    if (std::string e = finite(names[i], values[i]); !e.empty()) return e;
  }
  if (t.n_steps < 1) return "n_steps " + std::to_string(t.n_steps) + " is below 1";
  if (t.discount < 0 || t.discount > 1) {
    return "discount " + std::to_string(t.discount) + " is outside [0, 1]";
  }
  if (t.terminal && t.discount != 0) {
    return "discount " + std::to_string(t.discount) + " with terminal set (must be 0)";
  }
  if (t.terminal && t.truncated) return "terminal and truncated are both set";
  return {};
}

}  // namespace

std::string validate(const StateRecord& state) { return check_state("state", state); }

std::string validate(const Transition& t) {
  if (std::string e = check_state("state", t.state); !e.empty()) return e;
  if (std::string e = check_state("next", t.next); !e.empty()) return e;
  if (std::string e = check_same_objects(t.state, t.next); !e.empty()) return e;
  if (std::string e = check_action(t.action, t.state.objects.size()); !e.empty()) return e;
  if (std::string e = check_returns(t); !e.empty()) return e;
  if (t.step < 0) return "step " + std::to_string(t.step) + " is negative";
  if (t.actor_id < 0) return "actor_id " + std::to_string(t.actor_id) + " is negative";
  return {};
}

}  // namespace flatslide
