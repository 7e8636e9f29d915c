// The safety check every tool path passes before any command is sent
// (SafetyLimits, robot_config.h): numbers finite, every waypoint inside the
// workspace box and the reach, no press deeper than the limit below the
// slid object's top, speeds and accelerations positive and under the caps.
#pragma once

#include <string>

#include "flatslide/robot_config.h"
#include "flatslide/tool_path.h"

namespace flatslide {

// The robot base's z axis in the table frame (inverse of TableInBase), m.
Vec2 base_axis_in_table(const TableInBase& t);
// A base-frame point (m) in the table frame: Rz(-yaw) (p_base - (x, y, z)).
std::array<double, 3> base_to_table(const std::array<double, 3>& p_base, const TableInBase& t);

// "" when `path` keeps every limit; else the first move and limit broken,
// e.g. "move 3 (drag): y 0.2100 m is outside limits.box_y [-0.23, 0.18]".
std::string check_path(const ToolPath& path, const RobotConfig& config);

}  // namespace flatslide
