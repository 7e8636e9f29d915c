#include "flatslide/motion_safety.h"

#include <cmath>
#include <cstdio>

namespace flatslide {

namespace {

std::string move_name(size_t i, const ToolMove& m) {
  return "move " + std::to_string(i + 1) + " (" + m.phase + ")";
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// "" or what this one move breaks.
std::string check_move(const ToolMove& m, double object_top, Vec2 base, const SafetyLimits& l) {
  for (double v : {m.to[0], m.to[1], m.to[2], m.speed, m.accel}) {
    if (!std::isfinite(v)) return "a value is not finite";
  }
  const double x = m.to[0], y = m.to[1], z = m.to[2];
  if (x < l.box_x[0] || x > l.box_x[1]) {
    return fmt("x %.4f m is outside limits.box_x [%g, %g]", x, l.box_x[0], l.box_x[1]);
  }
  if (y < l.box_y[0] || y > l.box_y[1]) {
    return fmt("y %.4f m is outside limits.box_y [%g, %g]", y, l.box_y[0], l.box_y[1]);
  }
  if (z < l.z_min || z > l.z_max) {
    return fmt("z %.4f m is outside [limits.z_min %g, limits.z_max %g]", z, l.z_min, l.z_max);
  }
  if (z < object_top - l.max_press_depth - 1e-9) {
    return fmt("z %.4f m presses %.4f m below the object's top, deeper than limits.max_press_depth"
               " %g", z, object_top - z, l.max_press_depth);
  }
  const double r = std::hypot(x - base.x, y - base.y);
  if (r > l.reach) return fmt("%.4f m from the base axis, beyond limits.reach %g", r, l.reach);
  if (!(m.speed > 0) || m.speed > l.max_speed) {
    return fmt("speed %g m/s is outside (0, limits.max_speed %g]", m.speed, l.max_speed);
  }
  if (!(m.accel > 0) || m.accel > l.max_accel) {
    return fmt("acceleration %g m/s^2 is outside (0, limits.max_accel %g]", m.accel, l.max_accel);
  }
  return "";
}

}  // namespace

std::array<double, 3> base_to_table(const std::array<double, 3>& p, const TableInBase& t) {
  const double x = p[0] - t.x, y = p[1] - t.y, c = std::cos(t.yaw), s = std::sin(t.yaw);
  return {c * x + s * y, -s * x + c * y, p[2] - t.z};
}

Vec2 base_axis_in_table(const TableInBase& t) {
  const std::array<double, 3> axis = base_to_table({0, 0, 0}, t);
  return {axis[0], axis[1]};
}

std::string check_path(const ToolPath& path, const RobotConfig& config) {
  if (!path.plan.ok) return "no drag planned: " + path.plan.rejected_reason;
  if (path.moves.empty()) return "the path has no move";
  if (!std::isfinite(path.object_top)) return "the object's top is not finite";
  const Vec2 base = base_axis_in_table(config.table);
  for (size_t i = 0; i < path.moves.size(); ++i) {
    const std::string e = check_move(path.moves[i], path.object_top, base, config.limits);
    if (!e.empty()) return move_name(i, path.moves[i]) + ": " + e;
  }
  return "";
}

}  // namespace flatslide
