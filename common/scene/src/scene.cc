#include "flatslide/scene.h"

#include <cmath>
#include <numbers>

namespace flatslide {

namespace {
constexpr double kPi = std::numbers::pi;

Polygon regular_polygon(int sides, double circumradius, double phase) {
  Polygon p;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2 * kPi * i / sides;
    p.push_back({circumradius * std::cos(a), circumradius * std::sin(a)});
  }
  return p;
}

Polygon centred(Polygon poly) {
  const Vec2 c = centroid(poly);
  return translated(poly, Vec2{} - c);
}

struct KindInfo {
  ShapeKind kind;
  std::string_view name;
};
constexpr KindInfo kKinds[] = {
    {ShapeKind::kTriangleEquilateral, "triangle_equilateral"},
    {ShapeKind::kTriangleRight, "triangle_right"},
    {ShapeKind::kTriangleIsosceles, "triangle_isosceles"},
    {ShapeKind::kRectangle, "rectangle"},
    {ShapeKind::kDisc, "disc"},
    {ShapeKind::kHexagon, "hexagon"},
    {ShapeKind::kTrapezoid, "trapezoid"},
};
constexpr std::string_view kEdgeNames[] = {"x_min", "x_max", "y_min", "y_max"};
}  // namespace

bool is_novel(ShapeKind kind) {
  return kind == ShapeKind::kHexagon || kind == ShapeKind::kTrapezoid;
}

std::string_view shape_name(ShapeKind kind) {
  for (const KindInfo& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "unknown";
}

bool shape_from_name(std::string_view name, ShapeKind& kind) {
  for (const KindInfo& k : kKinds) {
    if (k.name == name) {
      kind = k.kind;
      return true;
    }
  }
  return false;
}

Polygon footprint(const ShapeSpec& s) {
  const double a = s.size_a;
  const double b = s.size_b;
  switch (s.kind) {
    case ShapeKind::kTriangleEquilateral:
      return centred({{0, 0}, {a, 0}, {a / 2, a * std::sqrt(3.0) / 2}});
    case ShapeKind::kTriangleRight:
      return centred({{0, 0}, {a, 0}, {0, b}});
    case ShapeKind::kTriangleIsosceles:
      return centred({{0, 0}, {a, 0}, {a / 2, b}});
    case ShapeKind::kRectangle:
      return {{-a / 2, -b / 2}, {a / 2, -b / 2}, {a / 2, b / 2}, {-a / 2, b / 2}};
    case ShapeKind::kDisc:
      return regular_polygon(12, a / 2, 0);
    case ShapeKind::kHexagon:
      return regular_polygon(6, a / 2, 0);
    case ShapeKind::kTrapezoid:
      return centred({{0, 0}, {a, 0}, {0.75 * a, b}, {0.25 * a, b}});
  }
  return {};
}

std::string_view edge_name(Edge edge) { return kEdgeNames[static_cast<int>(edge)]; }

bool edge_from_name(std::string_view name, Edge& edge) {
  for (Edge e : kAllEdges) {
    if (edge_name(e) == name) {
      edge = e;
      return true;
    }
  }
  return false;
}

void edge_line(const TableSpec& table, Edge edge, Vec2& n, double& c) {
  switch (edge) {
    case Edge::kXMin: n = {-1, 0}; c = table.size_x / 2; return;
    case Edge::kXMax: n = {1, 0}; c = table.size_x / 2; return;
    case Edge::kYMin: n = {0, -1}; c = table.size_y / 2; return;
    case Edge::kYMax: n = {0, 1}; c = table.size_y / 2; return;
  }
}

int Scene::target_count() const {
  int n = 0;
  for (const ObjectSpec& o : objects) n += o.target ? 1 : 0;
  return n;
}

Polygon world_footprint(const ShapeSpec& shape, const Pose2& pose) {
  return transformed(footprint(shape), pose);
}

Polygon world_footprint(const ObjectSpec& object) {
  return world_footprint(object.shape, object.pose);
}

std::string validate_shape(const ShapeSpec& s) {
  auto out_of = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
  if (out_of(s.size_a, 0.03, 0.12)) return "size_a must be in [0.03, 0.12] m";
  const bool uses_b = s.kind == ShapeKind::kTriangleRight ||
                      s.kind == ShapeKind::kTriangleIsosceles ||
                      s.kind == ShapeKind::kRectangle || s.kind == ShapeKind::kTrapezoid;
  if (uses_b && out_of(s.size_b, 0.03, 0.12)) return "size_b must be in [0.03, 0.12] m";
  if (out_of(s.thickness, 0.008, 0.025)) return "thickness must be in [0.008, 0.025] m";
  const Polygon poly = footprint(s);
  if (inner_clearance_convex(poly, Vec2{}) < s.thickness / 2 + 0.002) {
    return "shape too thin for its thickness: inradius must exceed thickness/2 + 2 mm";
  }
  return "";
}

}  // namespace flatslide
