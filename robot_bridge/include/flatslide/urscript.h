// URScript for the UR controller's secondary interface (port 30002): one
// program per slide, a movel per tool move, poses in the base frame. Only
// paths that pass check_path (motion_safety.h) become a program.
#pragma once

#include <array>
#include <string>

#include "flatslide/robot_config.h"
#include "flatslide/tool_path.h"

namespace flatslide {

// The base-frame pose p[x, y, z, rx, ry, rz] (m, axis-angle rad) of a
// table-frame tool point, with the configured tool rotation.
std::array<double, 6> base_pose(const std::array<double, 3>& p_table, const RobotConfig& config);

struct UrProgram {
  std::string script;  // "def flatslide_slide():\n  movel(p[...], a=A, v=V)\n...end\n"
  std::string error;   // why there is no script (check_path's words)
  bool ok() const { return error.empty(); }
};

UrProgram urscript_for(const ToolPath& path, const RobotConfig& config);

// The movel line of one move ("  movel(p[...], a=A, v=V)\n"), unchecked:
// for paths check_path passed.
std::string movel_line(const ToolMove& m, const RobotConfig& config);
// A one-move program of a checked path (motion_executor.h sends these).
std::string move_program(const ToolMove& m, const RobotConfig& config);

}  // namespace flatslide
