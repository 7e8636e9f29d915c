// Runs a tool path on the arm, move by move: each move is a one-movel
// program (urscript.h), sent when the tool has reached the previous move's
// end; the watchdog (motion_watchdog.h) sees every state packet. The path
// must pass check_path first, or nothing is sent.
#pragma once

#include <string>

#include "flatslide/motion_watchdog.h"
#include "flatslide/robot_config.h"
#include "flatslide/tool_path.h"
#include "flatslide/ur_link.h"

namespace flatslide {

struct MotionOutcome {
  bool completed = false;  // every move reached its end
  bool stopped = false;    // the bridge sent stopl (watchdog or a timeout)
  int moves_done = 0;
  std::string reason;      // why it did not complete
};

inline constexpr double kArriveTolerance = 0.002;  // m, a move counts as done this close to its end
inline constexpr char kStopScript[] = "stopl(2.0)\n";  // decelerate at 2 m/s^2

// Throws UrLinkError when the link itself fails mid-path (after trying to
// send stopl).
MotionOutcome execute_path(const ToolPath& path, const RobotConfig& config, UrLink& link,
                           MotionWatchdog& watchdog);

}  // namespace flatslide
