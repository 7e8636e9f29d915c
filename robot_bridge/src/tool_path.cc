#include "flatslide/tool_path.h"

#include <cmath>
#include <string>

namespace flatslide {

ToolPath plan_tool_path(const Scene& scene, const std::vector<ObjectState>& states,
                        const SimConfig& sim, const MotionConfig& motion, const SlideAction& a) {
  ToolPath path;
  const int n = static_cast<int>(scene.objects.size());
  if (a.object < 0 || a.object >= n || static_cast<int>(states.size()) != n) {
    path.plan.rejected_reason = "object index " + std::to_string(a.object) + " out of range";
    return path;
  }
  if (!std::isfinite(a.distance) || !std::isfinite(a.angle)) {
    path.plan.rejected_reason = "non-finite distance or angle";
    return path;
  }
  const ObjectState& s = states[a.object];
  if (s.fell) {
    path.plan.rejected_reason = "object " + std::to_string(a.object) + " is off the table";
    return path;
  }
  path.plan = plan_drag(scene, states, sim.workspace, sim.primitive, a.object, {s.pose.x, s.pose.y},
                        a.distance, a.angle);
  if (!path.plan.ok) return path;
  path.object_top = s.z + scene.objects[a.object].shape.thickness / 2;
  const double above = path.object_top + motion.approach_height;
  const double press = path.object_top - motion.press_depth;
  const Vec2 p0 = path.plan.start, p1 = path.plan.end;
  const double v = motion.move_speed, acc = motion.move_accel;
  path.moves = {
      {{p0.x, p0.y, above}, v, acc, "approach"},
      {{p0.x, p0.y, press}, v, acc, "descend"},
      {{p1.x, p1.y, press}, motion.drag_speed, motion.drag_accel, "drag"},
      {{p1.x, p1.y, above}, v, acc, "lift"},
      {motion.retreat, v, acc, "retreat"},
  };
  return path;
}

}  // namespace flatslide
