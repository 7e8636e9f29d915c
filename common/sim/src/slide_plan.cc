#include "flatslide/slide_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flatslide/table_guard.h"

namespace flatslide {

namespace {

// m: footprints this close count as touching in the shove model.
constexpr double kShoveSlack = 0.002;
// m: a drag overlapping an object across its direction by less only grazes
// it (deflects it sideways) in the shove model. 1 cm: with this constant
// set to 0 / 0.01 / 0.02 m the scripted expert took 8.90 / 8.20 / 8.04
// actions on c9 and 4.80 / 4.44 / 3.96 on c6 (`build/tools/evaluate
// --config F --suites c9,c6 --episodes 50`, F the shove guard on), and a
// trained agent scored the same at 0 and 0.01.
constexpr double kShoveMinOverlap = 0.01;

std::string describe_reach(Vec2 p, double dist, double usable) {
  std::ostringstream os;
  os << "press point (" << p.x << ", " << p.y << ") m is " << dist
     << " m from the robot base, beyond the usable reach " << usable << " m";
  return os.str();
}

// m: the distance bounded, then clipped so the whole path stays in reach
// and (keep_on_table) on the table.
double reach_and_table(const Scene& scene, const WorkspaceConfig& w, const PrimitiveConfig& pc,
                       Vec2 rel, Vec2 start, Vec2 dir, double distance, SlidePlan& plan) {
  const double usable = w.usable_reach();
  double d = std::clamp(distance, pc.d_min, pc.d_max);
  // Largest t with |rel + t dir| <= usable.
  const double b = dot(rel, dir);
  const double t_max = -b + std::sqrt(std::max(0.0, b * b - dot(rel, rel) + usable * usable));
  if (d > t_max) {
    d = t_max;
    plan.clipped = true;
  }
  if (pc.keep_on_table) {
    const double t_table = table_room(scene.table.rect(), pc.edge_margin, start, dir);
    if (d > t_table) {
      d = t_table;
      plan.clipped = plan.table_clipped = true;
    }
  }
  return d;
}

// m: d shortened so that no object the shove model moves ends with its
// centroid within edge_margin of an edge it approaches.
double shove_guard(const Scene& scene, const std::vector<ObjectState>& states,
                   const PrimitiveConfig& pc, int mover, Vec2 dir, double d, SlidePlan& plan) {
  if (mover < 0 || !pc.keep_on_table || !pc.guard_shoved) return d;
  // The mover first, then every other object still on the table.
  std::vector<Polygon> footprints;
  std::vector<Vec2> centroids;
  const auto add = [&](int i) {
    footprints.push_back(world_footprint(scene.objects[i].shape, states[i].pose));
    centroids.push_back({states[i].pose.x, states[i].pose.y});
  };
  add(mover);
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (i != mover && !states[i].fell) add(i);
  }
  const double g = guarded_distance(footprints, centroids, /*mover=*/0, dir, d,
                                    scene.table.rect(), pc.edge_margin, kShoveSlack,
                                    kShoveMinOverlap);
  if (g < d) plan.clipped = plan.table_clipped = plan.shove_clipped = true;
  return std::min(g, d);
}

}  // namespace

SlidePlan plan_drag(const Scene& scene, const std::vector<ObjectState>& states,
                    const WorkspaceConfig& workspace, const PrimitiveConfig& primitive,
                    int mover, Vec2 start, double distance, double angle) {
  SlidePlan plan;
  const Vec2 rel = start - workspace.robot_base;
  if (norm(rel) > workspace.usable_reach()) {
    plan.rejected_reason = describe_reach(start, norm(rel), workspace.usable_reach());
    return plan;
  }
  const Vec2 dir{std::cos(angle), std::sin(angle)};
  double d = reach_and_table(scene, workspace, primitive, rel, start, dir, distance, plan);
  d = shove_guard(scene, states, primitive, mover, dir, d, plan);
  plan.ok = true;
  plan.start = start;
  plan.distance = d;
  plan.end = start + d * dir;
  return plan;
}

}  // namespace flatslide
