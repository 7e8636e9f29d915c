// The task's judgement of a scene: overhang, graspability, success,
// failure, and the reward (the paper's eq. 8 and its extra reward, 4.3).
// Pure geometry on poses: no physics here.
#pragma once

#include <array>
#include <vector>

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide {

struct TaskConfig {
  // A target is graspable past an edge when at least this fraction of its
  // footprint area lies beyond that graspable edge.
  double min_overhang_fraction = 0.2;
  // ... and its centre of mass is at least this far inside the table (m).
  double com_margin = 0.01;
  int max_steps = 15;               // actions per episode before failure
};

struct RewardConfig {
  bool sparse = true;               // -1 per step unless the step succeeds
  bool extra = true;                // the extra reward r_e = n_t / n_0
  double extra_weight = 1.0;        // r = r_sparse + extra_weight * r_e
};

// Where one object is after a step (table frame), as the simulator saw it.
struct ObjectState {
  Pose2 pose;          // centroid position (m) and yaw (rad)
  double z = 0;        // m, centre of mass height above the table surface
  double tilt = 0;     // rad, angle between body z and table z
  bool fell = false;   // fell off the table (simulator's rule)
};

struct ObjectStatus {
  double overhang_fraction = 0;            // area off the table / area
  std::array<double, 4> overhang_past{};   // fraction beyond each Edge
  bool com_inside = false;                 // COM >= com_margin inside table
  bool reachable = false;                  // grasp point within usable reach
  bool graspable = false;                  // target meeting all conditions
  int grasp_edge = -1;                     // Edge index used, -1 if none
  double goal_distance = 0;                // m, to the nearest goal line
};

struct TaskStatus {
  std::vector<ObjectStatus> objects;
  bool any_fell = false;
  bool all_targets_graspable = false;
  bool success() const { return all_targets_graspable && !any_fell; }
};

// Judges every object. `states[i]` belongs to `scene.objects[i]` (shape and
// target flag are read from the scene; poses from `states`).
TaskStatus evaluate_task(const Scene& scene, const std::vector<ObjectState>& states,
                         const WorkspaceConfig& workspace, const TaskConfig& task);

}  // namespace flatslide
