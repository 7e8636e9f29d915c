// Planar geometry in the table frame: points, poses, polygons.
//
// Table frame: origin at the centre of the table top, x along the table's
// length, y across it, z up; z = 0 is the table surface. Lengths in metres,
// angles in radians, counter-clockwise positive.
#pragma once

#include <vector>

namespace flatslide {

struct Vec2 {
  double x = 0;  // metres
  double y = 0;  // metres
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double norm(Vec2 a);

// A rigid planar pose: position (metres) and yaw (radians) in the table frame.
struct Pose2 {
  double x = 0;
  double y = 0;
  double yaw = 0;
};

// Maps a point from the frame described by `pose` into its parent frame.
Vec2 apply(const Pose2& pose, Vec2 p);

// A simple polygon, vertices counter-clockwise, not repeating the first.
using Polygon = std::vector<Vec2>;

// Signed area (positive for counter-clockwise), square metres.
double signed_area(const Polygon& poly);
double area(const Polygon& poly);
// Area centroid. Precondition: area(poly) > 0.
Vec2 centroid(const Polygon& poly);
// Second moment of area about the centroid: {Ixx=∫y², Iyy=∫x², Ixy=∫xy}, m^4.
struct AreaMoments {
  double ixx = 0;
  double iyy = 0;
  double ixy = 0;
};
AreaMoments area_moments(const Polygon& poly);

Polygon transformed(const Polygon& poly, const Pose2& pose);
Polygon translated(const Polygon& poly, Vec2 offset);

// Part of `poly` on the side n·p <= c of the line n·p = c (Sutherland-Hodgman;
// exact area for any simple polygon against one half-plane).
Polygon clip_halfplane(const Polygon& poly, Vec2 n, double c);

// Axis-aligned rectangle [x_min, x_max] x [y_min, y_max], metres.
struct Rect {
  double x_min = 0;
  double x_max = 0;
  double y_min = 0;
  double y_max = 0;
  bool contains(Vec2 p) const {
    return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max;
  }
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

Polygon clip_rect(const Polygon& poly, const Rect& rect);
Rect bounding_rect(const Polygon& poly);
bool rects_overlap(const Rect& a, const Rect& b, double margin = 0);

// The convex polygon moved inward by `distance` along every edge normal.
// Precondition: convex, counter-clockwise, inradius > distance.
Polygon inset_convex(const Polygon& poly, double distance);

// Largest radius of a disc centred at `p` inside the convex polygon
// (negative when p lies outside).
double inner_clearance_convex(const Polygon& poly, Vec2 p);

// Whether two convex polygons intersect (separating axis test), allowing
// `margin` metres of clearance to count as intersecting.
bool convex_overlap(const Polygon& a, const Polygon& b, double margin = 0);

// Whether the polygon is convex and counter-clockwise.
bool is_convex_ccw(const Polygon& poly);

// Convex hull, counter-clockwise, without collinear points (monotone chain).
// Fewer than 3 distinct points come back as given (deduplicated).
Polygon convex_hull(std::vector<Vec2> points);

// Distance from p to the segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

}  // namespace flatslide
