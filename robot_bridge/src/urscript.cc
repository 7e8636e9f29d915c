#include "flatslide/urscript.h"

#include <cmath>
#include <cstdio>

#include "flatslide/motion_safety.h"

namespace flatslide {

std::array<double, 6> base_pose(const std::array<double, 3>& p, const RobotConfig& config) {
  const TableInBase& t = config.table;
  const double c = std::cos(t.yaw), s = std::sin(t.yaw);
  const std::array<double, 3>& r = config.motion.tool_rotation;
  return {c * p[0] - s * p[1] + t.x, s * p[0] + c * p[1] + t.y, p[2] + t.z, r[0], r[1], r[2]};
}

std::string movel_line(const ToolMove& m, const RobotConfig& config) {
  const std::array<double, 6> q = base_pose(m.to, config);
  char line[256];
  std::snprintf(line, sizeof line, "  movel(p[%.6f, %.6f, %.6f, %.6f, %.6f, %.6f], a=%.4f, v=%.4f)\n",
                q[0], q[1], q[2], q[3], q[4], q[5], m.accel, m.speed);
  return line;
}

std::string move_program(const ToolMove& m, const RobotConfig& config) {
  return "def flatslide_move():\n" + movel_line(m, config) + "end\n";
}

UrProgram urscript_for(const ToolPath& path, const RobotConfig& config) {
  UrProgram out;
  out.error = check_path(path, config);
  if (!out.ok()) return out;
  std::string script = "def flatslide_slide():\n";
  for (const ToolMove& m : path.moves) script += movel_line(m, config);
  script += "end\n";
  out.script = std::move(script);
  return out;
}

}  // namespace flatslide
