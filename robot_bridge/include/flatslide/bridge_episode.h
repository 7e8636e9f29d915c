// One episode of the bridge: capture, perceive, judge success from the
// perceived poses, decide (bridge_policy.h), plan the tool path, check it
// against every safety limit, and act, until success, a fall, the step
// limit or a refusal. An image identical to the one before the last slide
// (a frozen camera, a stale frame) is refused. The same loop drives the
// real lab and the simulated one (bridge_io.h). Each step is logged
// (bridge_log.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "flatslide/bridge_io.h"
#include "flatslide/bridge_policy.h"
#include "flatslide/robot_config.h"

namespace flatslide {

enum class BridgeMode {
  kAutomatic,
  kStep,    // the operator confirms each path before it is sent
  kDryRun,  // perceive, decide, draw the planned path; send nothing
};

class BridgeLog;

struct BridgeSetup {
  EnvConfig env;              // the settings the policy was trained with
  TableSpec table;            // the table it was trained on (default.yaml's)
  RobotConfig robot;           // perception's camera and residual bound included
  BridgeMode mode = BridgeMode::kAutomatic;
  // kStep: shown the planned action, returns true to send it.
  std::function<bool(const std::string& action)> confirm;
  uint64_t seed = 1;          // the twin's random draws (greedy acting needs none)
  // Asked before each step (never mid-motion); true ends the episode ("stopped").
  std::function<bool()> stop;
};

struct EpisodeReport {
  bool success = false;
  int actions = 0;          // paths sent to the arm
  std::string end;          // success, step_limit, fell, perception, refused, motion, dry_run, operator, stopped
  std::string reason;       // what happened, for the log
};

// `log` may be null.
EpisodeReport run_bridge_episode(Camera& camera, Arm& arm, const Actor& act, SlideEnv& twin,
                                 const ObjectCatalogue& catalogue, const BridgeSetup& setup,
                                 const std::string& episode, BridgeLog* log);

}  // namespace flatslide
