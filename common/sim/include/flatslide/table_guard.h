// The table guard of the sliding primitive (PrimitiveConfig::keep_on_table,
// guard_shoved): how far a drag may go so that no object's centroid ends
// closer than a margin to a table edge. Pure geometry, table frame, metres.
#pragma once

#include <vector>

#include "flatslide/geometry.h"

namespace flatslide {

// Largest t >= 0 with p + t dir at least `margin` inside every edge of
// `table` that dir approaches (0 when p is already closer; +infinity when
// dir approaches none). dir: unit vector.
double table_room(const Rect& table, double margin, Vec2 p, Vec2 dir);

// Distance the convex footprint `moving` travels along unit `dir` before it
// touches the convex footprint `still` (0 if they already touch or overlap,
// +infinity if it never does). Both counter-clockwise.
double contact_distance(const Polygon& moving, const Polygon& still, Vec2 dir);

// m, how far the two footprints' extents across unit `dir` overlap
// (negative: the gap between them). A drag along dir can only graze an
// object it overlaps by little; a graze deflects it instead of pushing it.
double across_overlap(const Polygon& a, const Polygon& b, Vec2 dir);

// The shove model: object `mover` is dragged along dir; an object starts
// moving with the first object that reaches it (contact_distance less
// `slack`, m, so near misses count as hits) across at least `min_overlap`
// (m, across_overlap) and then moves exactly along dir, as does everything
// it reaches in turn. Returns, per object, the mover's travel at which it
// starts moving (+infinity: never; 0 for mover).
std::vector<double> shove_start(const std::vector<Polygon>& footprints, int mover, Vec2 dir,
                                double slack, double min_overlap = 0);

// The longest drag (at most `distance`) after which every object the shove
// model moves keeps its centroid `margin` inside every edge it approaches.
// centroids[i] belongs to footprints[i].
double guarded_distance(const std::vector<Polygon>& footprints, const std::vector<Vec2>& centroids,
                        int mover, Vec2 dir, double distance, const Rect& table, double margin,
                        double slack, double min_overlap = 0);

}  // namespace flatslide
