#include "flatslide/task.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace flatslide {
namespace {

// Below this area (m^2) a clipped part counts as empty: its centroid would
// be numerical noise.
constexpr double kTinyArea = 1e-12;

// Overhang beyond one edge and where its grasp point lies.
struct EdgePart {
  double fraction = 0;  // area beyond the edge line / footprint area
  bool reachable = false;
};

EdgePart part_beyond(const Polygon& poly, double poly_area, const TableSpec& table, Edge e,
                     const WorkspaceConfig& workspace) {
  Vec2 n;
  double c = 0;
  edge_line(table, e, n, c);
  // Keep n·p >= c: the half-plane -n·p <= -c.
  const Polygon beyond = clip_halfplane(poly, Vec2{} - n, -c);
  const double a = area(beyond);
  EdgePart part;
  if (a <= kTinyArea) return part;
  part.fraction = a / poly_area;
  part.reachable = norm(centroid(beyond) - workspace.robot_base) <= workspace.usable_reach();
  return part;
}

bool centre_inside(const Rect& r, Vec2 p, double margin) {
  return p.x - r.x_min >= margin && r.x_max - p.x >= margin && p.y - r.y_min >= margin &&
         r.y_max - p.y >= margin;
}

// Picks the grasp edge and fills graspable / grasp_edge / reachable.
void judge_grasp(const std::array<EdgePart, 4>& parts, const TableSpec& table,
                 const TaskConfig& task, ObjectStatus& s) {
  int most = -1;  // graspable edge overhung most, for `reachable`
  for (int e = 0; e < 4; ++e) {
    if (!table.graspable[e] || parts[e].fraction <= 0) continue;
    if (most < 0 || parts[e].fraction > parts[most].fraction) most = e;
    const bool ok = s.target && !s.fell && s.com_inside && parts[e].reachable &&
                    parts[e].fraction >= task.min_overhang_fraction;
    if (ok && (s.grasp_edge < 0 || parts[e].fraction > parts[s.grasp_edge].fraction)) {
      s.grasp_edge = e;
    }
  }
  s.graspable = s.grasp_edge >= 0;
  const int judged = s.graspable ? s.grasp_edge : most;
  s.reachable = judged >= 0 && parts[judged].reachable;
}

ObjectStatus evaluate_object(const ObjectSpec& spec, const ObjectState& state,
                             const TableSpec& table, const WorkspaceConfig& workspace,
                             const TaskConfig& task) {
  ObjectStatus s;
  s.target = spec.target;
  s.fell = state.fell;
  const Polygon poly = world_footprint(spec.shape, state.pose);
  const double a = area(poly);
  const Rect rect = table.rect();
  s.overhang_fraction = std::max(0.0, 1.0 - area(clip_rect(poly, rect)) / a);
  std::array<EdgePart, 4> parts;
  for (Edge e : kAllEdges) {
    const int i = static_cast<int>(e);
    parts[i] = part_beyond(poly, a, table, e, workspace);
    s.overhang_past[i] = parts[i].fraction;
  }
  const Vec2 p{state.pose.x, state.pose.y};
  s.com_inside = centre_inside(rect, p, task.com_margin);
  judge_grasp(parts, table, task, s);
  s.goal_distance = goal_distance(table, task.com_margin, p);
  return s;
}

}  // namespace

double goal_distance(const TableSpec& table, double com_margin, Vec2 p) {
  const Rect r = table.rect();
  const double x0 = r.x_min + com_margin, x1 = r.x_max - com_margin;
  const double y0 = r.y_min + com_margin, y1 = r.y_max - com_margin;
  // Sides of the shrunk rectangle, indexed by Edge.
  const std::array<std::array<Vec2, 2>, 4> sides = {{{Vec2{x0, y0}, Vec2{x0, y1}},
                                                     {Vec2{x1, y0}, Vec2{x1, y1}},
                                                     {Vec2{x0, y0}, Vec2{x1, y0}},
                                                     {Vec2{x0, y1}, Vec2{x1, y1}}}};
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 4; ++e) {
    if (table.graspable[e]) {
      best = std::min(best, point_segment_distance(p, sides[e][0], sides[e][1]));
    }
  }
  return best;
}

TaskStatus evaluate_task(const Scene& scene, const std::vector<ObjectState>& states,
                         const WorkspaceConfig& workspace, const TaskConfig& task) {
  if (states.size() != scene.objects.size()) {
    throw std::invalid_argument("evaluate_task: " + std::to_string(states.size()) + " states for " +
                                std::to_string(scene.objects.size()) + " objects");
  }
  TaskStatus status;
  status.objects.reserve(states.size());
  int targets = 0;
  bool all = true;
  for (size_t i = 0; i < states.size(); ++i) {
    const ObjectStatus s =
        evaluate_object(scene.objects[i], states[i], scene.table, workspace, task);
    status.any_fell = status.any_fell || s.fell;
    if (s.target) {
      ++targets;
      all = all && s.graspable;
    }
    status.objects.push_back(s);
  }
  status.all_targets_graspable = targets > 0 && all;
  return status;
}

std::string_view episode_end_name(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kNone: return "none";
    case EpisodeEnd::kSuccess: return "success";
    case EpisodeEnd::kFell: return "fell";
    case EpisodeEnd::kStepLimit: return "step_limit";
    case EpisodeEnd::kUnstable: return "unstable";
  }
  return "unknown";
}

}  // namespace flatslide
