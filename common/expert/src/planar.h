// Internal: the expert's planar model of a scene (footprints at poses),
// overhang geometry, target plans and the cost-to-go. Table frame, metres.
#pragma once

#include <vector>

#include "flatslide/expert.h"

namespace flatslide::expert_internal {

// The objects' footprints where they are now (or are predicted to be).
struct Layout {
  TableSpec table;
  std::vector<Polygon> footprints;  // table frame; empty for fallen objects
  std::vector<double> areas;        // m^2
  std::vector<Vec2> centroids;      // m, table frame
  std::vector<bool> target;
  std::vector<bool> fell;
  int size() const { return static_cast<int>(footprints.size()); }
};

Layout make_layout(const Scene& scene, const std::vector<ObjectState>& states);
// Object i translated by `offset` (m), everything else unchanged.
Layout moved(const Layout& layout, int i, Vec2 offset);

// A graspable edge as a line: outward normal n, table side n·p <= c;
// tangent t = n turned +90 degrees.
struct EdgeFrame {
  Edge edge;
  Vec2 n, t;
  double c = 0;
};
std::vector<EdgeFrame> graspable_edges(const TableSpec& table);

// Fraction of `poly`'s area (`area`, m^2) beyond the line n·p = c.
double fraction_beyond(const Polygon& poly, double area, Vec2 n, double c);
// Largest overhang fraction of `poly` past any table edge.
double max_overhang(const Polygon& poly, double area, const TableSpec& table);
// Largest overhang fraction past the non-graspable edges only.
double max_overhang_ungraspable(const Polygon& poly, double area, const TableSpec& table);

// Shortest translation s >= 0 along unit `u` (n·u > 0) after which the
// overhang past edge `e` reaches `fraction`, limited so the centroid stays
// `margin` inside the edge. Returns a negative value when u points away.
double shift_for_overhang(const Polygon& poly, double area, Vec2 centroid, Vec2 u,
                          const EdgeFrame& e, double fraction, double margin);

// Inward distance of point p from the table's boundary (negative outside).
double inside_distance(const TableSpec& table, Vec2 p);

// How target `t` reaches edge `e`: the shift along n, its corridor and the
// objects in it.
struct Plan {
  int target = -1;
  EdgeFrame edge;
  double shift = 0;       // m along edge.n
  bool short_of_goal = false;  // even the deepest allowed shift stays below the minimum
  Polygon corridor;       // hull(F u F + shift n)
  std::vector<int> blockers;
  double cost = 0;        // estimated actions
};
Plan make_plan(const Layout& layout, int target, const EdgeFrame& edge, const ExpertConfig& cfg,
               const TaskConfig& task, const PrimitiveConfig& bounds);
// m, how far inside a graspable edge an aimed centroid stays.
double aim_margin(const ExpertConfig& cfg, const TaskConfig& task);
// m along e.n until the centroid is `margin` inside edge e (>= 0).
double shift_to_margin(Vec2 centroid, const EdgeFrame& e, double margin);
// Objects other than `self` (and `ignore`) meeting `region` within `margin`.
std::vector<int> objects_in(const Layout& layout, const Polygon& region, double margin, int self,
                            int ignore = -1);

// Whether target i counts as graspable in `layout` (the task's rule, reach aside).
bool graspable(const Layout& layout, int i, const TaskConfig& task);
std::vector<bool> graspable_all(const Layout& layout, const TaskConfig& task);

// Estimated actions still needed (step 3 of expert.h).
// `is_graspable[i]` says which targets are done (from the task or graspable()).
double cost_to_go(const Layout& layout, const std::vector<bool>& is_graspable,
                  const ExpertConfig& cfg, const TaskConfig& task,
                  const PrimitiveConfig& bounds);

}  // namespace flatslide::expert_internal
