// How the sliding primitive plans a drag before any physics runs: the pad's
// path after the distance bounds, the reach and the table and shove guards
// (PrimitiveConfig, table_guard.h). Pure geometry on object poses and
// shapes, what perception gives too: the simulator executes this plan, and
// a policy may predict it at act time (how far a slide it proposes will go).
#pragma once

#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "flatslide/scene.h"
#include "flatslide/sim_config.h"
#include "flatslide/task.h"

namespace flatslide {

struct SlidePlan {
  bool ok = false;               // false: the start is out of reach
  std::string rejected_reason;   // why, when not ok
  Vec2 start, end;               // m, the pad's path, table frame
  double distance = 0;           // m, |end - start|
  bool clipped = false;          // shortened by reach or either guard
  bool table_clipped = false;    // by the table guard (or the shove guard)
  bool shove_clipped = false;    // by the shove guard
};

// The drag of `distance` (m) at `angle` (rad, table frame) from `start`
// (table frame, m). `mover`: the object under the pad (-1: none), whose
// shove of the others the shove guard models; states[i] belongs to
// scene.objects[i] (fallen objects are ignored).
SlidePlan plan_drag(const Scene& scene, const std::vector<ObjectState>& states,
                    const WorkspaceConfig& workspace, const PrimitiveConfig& primitive,
                    int mover, Vec2 start, double distance, double angle);

}  // namespace flatslide
