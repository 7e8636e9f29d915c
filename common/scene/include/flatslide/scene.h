// What a scene is: a table and flat objects on it. Plain data, no physics.
//
// Frames: the table frame of geometry.h. An object's pose is the pose of its
// body frame, whose origin is the footprint's area centroid, on the table.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "flatslide/geometry.h"

namespace flatslide {

// Shape families. The last two are "novel": held out of training for the
// generalisation tests (the paper's Table 3).
enum class ShapeKind {
  kTriangleEquilateral,  // side = size_a
  kTriangleRight,        // legs size_a (along x) and size_b (along y)
  kTriangleIsosceles,    // base size_a, height size_b
  kRectangle,            // size_a x size_b
  kDisc,                 // diameter size_a (a 12-gon)
  kHexagon,              // novel: regular, across-corners size_a
  kTrapezoid,            // novel: base size_a, top size_a/2, height size_b
};
inline constexpr std::array<ShapeKind, 7> kAllShapeKinds = {
    ShapeKind::kTriangleEquilateral, ShapeKind::kTriangleRight,
    ShapeKind::kTriangleIsosceles,   ShapeKind::kRectangle,
    ShapeKind::kDisc,                ShapeKind::kHexagon,
    ShapeKind::kTrapezoid};

bool is_novel(ShapeKind kind);
std::string_view shape_name(ShapeKind kind);
// Returns false when `name` names no shape.
bool shape_from_name(std::string_view name, ShapeKind& kind);

struct ShapeSpec {
  ShapeKind kind = ShapeKind::kRectangle;
  double size_a = 0.06;     // metres, see ShapeKind
  double size_b = 0.06;     // metres, see ShapeKind (unused for some kinds)
  double thickness = 0.015; // metres, 0.01 to 0.02
};

// Footprint in the body frame (centroid at the origin), counter-clockwise.
Polygon footprint(const ShapeSpec& shape);

struct ObjectSpec {
  ShapeSpec shape;
  Pose2 pose;             // table frame
  bool target = false;
  double density = 700;   // kg/m^3 (wood, cardboard, books)
};

// Table edges, named by the coordinate they bound.
enum class Edge { kXMin = 0, kXMax = 1, kYMin = 2, kYMax = 3 };
inline constexpr std::array<Edge, 4> kAllEdges = {Edge::kXMin, Edge::kXMax,
                                                  Edge::kYMin, Edge::kYMax};
std::string_view edge_name(Edge edge);
bool edge_from_name(std::string_view name, Edge& edge);

struct TableSpec {
  double size_x = 0.40;  // metres, along the table frame's x
  double size_y = 0.32;  // metres
  // Edges the robot can reach past for a side grasp, indexed by Edge.
  std::array<bool, 4> graspable = {false, true, false, true};
  Rect rect() const { return {-size_x / 2, size_x / 2, -size_y / 2, size_y / 2}; }
};

// Outward normal of a table edge and the edge's offset: the edge is the
// line n·p = c, the table is n·p <= c.
void edge_line(const TableSpec& table, Edge edge, Vec2& n, double& c);

struct Scene {
  TableSpec table;
  std::vector<ObjectSpec> objects;
  int target_count() const;
};

// The object's footprint in the table frame at its pose.
Polygon world_footprint(const ObjectSpec& object);
Polygon world_footprint(const ShapeSpec& shape, const Pose2& pose);

// Empty when the shape is valid, otherwise a sentence naming the bad field.
// Valid: sizes 0.03 to 0.12 m, thickness 0.008 to 0.025 m, and an inradius
// larger than half the thickness plus 2 mm (the capsule edges must fit).
std::string validate_shape(const ShapeSpec& shape);

}  // namespace flatslide
