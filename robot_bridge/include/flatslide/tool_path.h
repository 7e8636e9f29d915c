// A slide (k, d, theta) as the UR3's tool moves: the drag planned exactly as
// the simulator plans it (plan_drag: distance bounds, reach, table and shove
// guards), then approach above the object's top, descend and press, drag,
// lift, retreat. Table frame, metres (robot_config.h).
#pragma once

#include <array>
#include <vector>

#include "flatslide/robot_config.h"
#include "flatslide/scene.h"
#include "flatslide/sim_actions.h"
#include "flatslide/sim_config.h"
#include "flatslide/slide_plan.h"
#include "flatslide/task.h"

namespace flatslide {

// One straight tool move to `to`.
struct ToolMove {
  std::array<double, 3> to{};  // m, tool centre point, table frame
  double speed = 0;            // m/s
  double accel = 0;            // m/s^2
  const char* phase = "";      // approach, descend, drag, lift, retreat
};

struct ToolPath {
  SlidePlan plan;              // the drag; plan.ok false: no move (rejected_reason says why)
  double object_top = 0;       // m, table-frame z of the slid object's top
  std::vector<ToolMove> moves;
};

// `states` as perception gives them (states[i] belongs to scene.objects[i]);
// `sim`: the settings the policy was trained with (bounds, reach, guards).
ToolPath plan_tool_path(const Scene& scene, const std::vector<ObjectState>& states,
                        const SimConfig& sim, const MotionConfig& motion, const SlideAction& a);

}  // namespace flatslide
