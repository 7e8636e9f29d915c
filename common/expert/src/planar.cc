#include "planar.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flatslide::expert_internal {

Layout make_layout(const Scene& scene, const std::vector<ObjectState>& states) {
  Layout l;
  l.table = scene.table;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const bool fell = states[i].fell;
    l.fell.push_back(fell);
    l.target.push_back(scene.objects[i].target);
    const Polygon f = world_footprint(scene.objects[i].shape, states[i].pose);
    l.footprints.push_back(fell ? Polygon{} : f);
    l.areas.push_back(area(f));
    l.centroids.push_back({states[i].pose.x, states[i].pose.y});
  }
  return l;
}

Layout moved(const Layout& layout, int i, Vec2 offset) {
  Layout l = layout;
  l.footprints[i] = translated(l.footprints[i], offset);
  l.centroids[i] = l.centroids[i] + offset;
  return l;
}

std::vector<EdgeFrame> graspable_edges(const TableSpec& table) {
  std::vector<EdgeFrame> out;
  for (Edge e : kAllEdges) {
    if (!table.graspable[static_cast<int>(e)]) continue;
    EdgeFrame f;
    f.edge = e;
    edge_line(table, e, f.n, f.c);
    f.t = {-f.n.y, f.n.x};
    out.push_back(f);
  }
  return out;
}

double fraction_beyond(const Polygon& poly, double area_m2, Vec2 n, double c) {
  if (poly.empty() || area_m2 <= 0) return 0;
  // The part beyond n·p = c is the part on the side (-n)·p <= -c.
  return area(clip_halfplane(poly, -1.0 * n, -c)) / area_m2;
}

double max_overhang(const Polygon& poly, double area_m2, const TableSpec& table) {
  double worst = 0;
  for (Edge e : kAllEdges) {
    Vec2 n;
    double c = 0;
    edge_line(table, e, n, c);
    worst = std::max(worst, fraction_beyond(poly, area_m2, n, c));
  }
  return worst;
}

double max_overhang_ungraspable(const Polygon& poly, double area_m2, const TableSpec& table) {
  double worst = 0;
  for (Edge e : kAllEdges) {
    if (table.graspable[static_cast<int>(e)]) continue;
    Vec2 n;
    double c = 0;
    edge_line(table, e, n, c);
    worst = std::max(worst, fraction_beyond(poly, area_m2, n, c));
  }
  return worst;
}

double shift_for_overhang(const Polygon& poly, double area_m2, Vec2 centroid, Vec2 u,
                          const EdgeFrame& e, double fraction, double margin) {
  const double un = dot(u, e.n);
  if (un <= 1e-6) return -1;
  // Centroid limit: n·(centroid + s u) <= c - margin.
  const double s_cap = std::max(0.0, (e.c - margin - dot(e.n, centroid)) / un);
  if (fraction_beyond(poly, area_m2, e.n, e.c) >= fraction) return 0;
  double lo = 0, hi = s_cap;
  if (fraction_beyond(translated(poly, s_cap * u), area_m2, e.n, e.c) < fraction) return s_cap;
  for (int it = 0; it < 30; ++it) {  // 30 halvings: sub-micrometre
    const double mid = 0.5 * (lo + hi);
    if (fraction_beyond(translated(poly, mid * u), area_m2, e.n, e.c) >= fraction) hi = mid;
    else lo = mid;
  }
  return hi;
}

double inside_distance(const TableSpec& table, Vec2 p) {
  const Rect r = table.rect();
  return std::min({p.x - r.x_min, r.x_max - p.x, p.y - r.y_min, r.y_max - p.y});
}

std::vector<int> objects_in(const Layout& layout, const Polygon& region, double margin, int self,
                            int ignore) {
  std::vector<int> out;
  for (int j = 0; j < layout.size(); ++j) {
    if (j == self || j == ignore || layout.fell[j]) continue;
    if (convex_overlap(region, layout.footprints[j], margin)) out.push_back(j);
  }
  return out;
}

double aim_margin(const ExpertConfig& cfg, const TaskConfig& task) {
  return task.com_margin + cfg.centroid_safety;
}

double shift_to_margin(Vec2 centroid, const EdgeFrame& e, double margin) {
  return std::max(0.0, e.c - margin - dot(e.n, centroid));
}

Plan make_plan(const Layout& layout, int target, const EdgeFrame& edge, const ExpertConfig& cfg,
               const TaskConfig& task, const PrimitiveConfig& bounds) {
  Plan p;
  p.target = target;
  p.edge = edge;
  const Polygon& f = layout.footprints[target];
  const double a = layout.areas[target];
  const Vec2 c = layout.centroids[target];
  const double margin = aim_margin(cfg, task);
  p.shift = shift_for_overhang(f, a, c, edge.n, edge, cfg.aim_overhang, margin);
  const double deepest = shift_to_margin(c, edge, task.com_margin);
  p.short_of_goal = fraction_beyond(translated(f, deepest * edge.n), a, edge.n, edge.c) <
                    task.min_overhang_fraction;
  std::vector<Vec2> pts = f;
  for (Vec2 v : f) pts.push_back(v + p.shift * edge.n);
  p.corridor = convex_hull(pts);
  p.blockers = objects_in(layout, p.corridor, cfg.corridor_margin, target);
  p.cost = 1 + p.shift / std::max(bounds.d_max, 1e-3) + (p.short_of_goal ? cfg.short_cost : 0);
  for (int b : p.blockers) p.cost += layout.target[b] ? cfg.target_blocker_cost : cfg.blocker_cost;
  return p;
}

bool graspable(const Layout& layout, int i, const TaskConfig& task) {
  if (!layout.target[i] || layout.fell[i]) return false;
  if (inside_distance(layout.table, layout.centroids[i]) < task.com_margin) return false;
  for (const EdgeFrame& e : graspable_edges(layout.table)) {
    const double f = fraction_beyond(layout.footprints[i], layout.areas[i], e.n, e.c);
    if (f >= task.min_overhang_fraction) return true;
  }
  return false;
}

std::vector<bool> graspable_all(const Layout& layout, const TaskConfig& task) {
  std::vector<bool> out(layout.size());
  for (int i = 0; i < layout.size(); ++i) out[i] = graspable(layout, i, task);
  return out;
}

double cost_to_go(const Layout& layout, const std::vector<bool>& is_graspable,
                  const ExpertConfig& cfg, const TaskConfig& task,
                  const PrimitiveConfig& bounds) {
  const std::vector<EdgeFrame> edges = graspable_edges(layout.table);
  double total = 0;
  for (int i = 0; i < layout.size(); ++i) {
    if (layout.fell[i]) continue;
    if (!layout.target[i]) {
      const double over = max_overhang(layout.footprints[i], layout.areas[i], layout.table);
      total += cfg.overhang_risk_cost * std::max(0.0, over - cfg.overhang_risk_free);
      continue;
    }
    if (is_graspable[i]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const EdgeFrame& e : edges) best = std::min(best, make_plan(layout, i, e, cfg, task, bounds).cost);
    total += best;
  }
  return total;
}

}  // namespace flatslide::expert_internal
