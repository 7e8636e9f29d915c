// inset_convex and inner_clearance_convex against hand-computed vertices and
// distances.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::diamond;
using testing::expect_same_vertices;
using testing::unit_square;

// The right isosceles triangle (0,0) (1,0) (0,1): inradius (a + b - c)/2,
// incentre (r, r).
const double kTriangleR = (2 - std::sqrt(2.0)) / 2;
const double kSqrt3 = std::sqrt(3.0);

struct InsetRow {
  std::string name;
  Polygon poly;
  double distance;
  Polygon want;
  bool within_precondition;  // distance < inradius
};

TEST(GeometryInsetTest, InsetConvexMovesEveryEdgeInwardByTheDistance) {
  const double r = kTriangleR;
  const std::vector<InsetRow> rows = {
      {"unit square by 0.1: [0.1,0.9]^2", unit_square(), 0.1,
       {{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}, {0.1, 0.9}}, true},
      {"unit square by 0: unchanged", unit_square(), 0, unit_square(), true},
      {"unit square by -0.1: grows to [-0.1,1.1]^2", unit_square(), -0.1,
       {{-0.1, -0.1}, {1.1, -0.1}, {1.1, 1.1}, {-0.1, 1.1}}, true},
      {"2x1 rectangle by 0.25: [0.25,1.75]x[0.25,0.75]", {{0, 0}, {2, 0}, {2, 1}, {0, 1}}, 0.25,
       {{0.25, 0.25}, {1.75, 0.25}, {1.75, 0.75}, {0.25, 0.75}}, true},
      // Insetting a triangle by half its inradius halves it about the incentre:
      // v -> (r,r) + (v - (r,r))/2.
      {"right triangle by r/2: halved about (r,r)", {{0, 0}, {1, 0}, {0, 1}}, r / 2,
       {{r / 2, r / 2}, {(1 + r) / 2, r / 2}, {r / 2, (1 + r) / 2}}, true},
      // Side 2 sqrt3 about the origin: inradius 1, so inset 0.5 halves it.
      {"equilateral triangle inradius 1 by 0.5: halved about the origin",
       {{0, -2}, {kSqrt3, 1}, {-kSqrt3, 1}}, 0.5, {{0, -1}, {kSqrt3 / 2, 0.5}, {-kSqrt3 / 2, 0.5}},
       true},
      // Inradius 1/sqrt2; a quarter of sqrt2 is half of it.
      {"diamond by sqrt2/4: halved", diamond(), std::sqrt(2.0) / 4,
       {{0.5, 0}, {0, 0.5}, {-0.5, 0}, {0, -0.5}}, true},
      {"unit square by its inradius 0.5: collapses to the centre", unit_square(), 0.5,
       {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}}, false},
      // Past the inradius the edge lines cross over: vertex (0,0) goes to
      // (0.75,0.75) and so on, the square of side 0.5 turned half a turn, still
      // counter-clockwise. Nothing flags it: callers must keep the precondition.
      {"unit square by 0.75, past its inradius: turned inside out, not detected", unit_square(),
       0.75, {{0.75, 0.75}, {0.25, 0.75}, {0.25, 0.25}, {0.75, 0.25}}, false},
  };
  for (const InsetRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Polygon got = inset_convex(row.poly, row.distance);
    expect_same_vertices(got, row.want, 1e-12);
    if (row.within_precondition) {
      EXPECT_TRUE(is_convex_ccw(got));
      // Each new vertex lies `distance` inside its two edges and no closer to the others.
      for (const Vec2& v : got) EXPECT_NEAR(inner_clearance_convex(row.poly, v), row.distance, 1e-12);
    }
  }
}

struct ClearanceRow {
  std::string name;
  Polygon poly;
  Vec2 p;
  double clearance;
};

TEST(GeometryInsetTest, InnerClearanceIsTheDistanceToTheNearestEdgeAndNegativeOutside) {
  const std::vector<ClearanceRow> rows = {
      {"unit square, centre: 0.5", unit_square(), {0.5, 0.5}, 0.5},
      {"unit square, (0.2,0.5): 0.2 to the left edge", unit_square(), {0.2, 0.5}, 0.2},
      {"unit square, (0.5,0.9): 0.1 to the top edge", unit_square(), {0.5, 0.9}, 0.1},
      {"unit square, on the right edge: 0", unit_square(), {1, 0.5}, 0},
      {"unit square, at a corner: 0", unit_square(), {0, 0}, 0},
      {"unit square, (1.5,0.5) outside: -0.5", unit_square(), {1.5, 0.5}, -0.5},
      // The most negative edge-line distance, not the Euclidean sqrt2 to the corner.
      {"unit square, (2,2) beyond a corner: -1", unit_square(), {2, 2}, -1},
      {"right triangle, incentre: r", {{0, 0}, {1, 0}, {0, 1}}, {kTriangleR, kTriangleR},
       kTriangleR},
      // Hypotenuse x + y = 1 is 0.2/sqrt2 from (0.4,0.4); the legs are 0.4 away.
      {"right triangle, (0.4,0.4): 0.2/sqrt2 to the hypotenuse", {{0, 0}, {1, 0}, {0, 1}},
       {0.4, 0.4}, 0.2 / std::sqrt(2.0)},
      {"diamond, centre: 1/sqrt2", diamond(), {0, 0}, 1 / std::sqrt(2.0)},
  };
  for (const ClearanceRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_NEAR(inner_clearance_convex(row.poly, row.p), row.clearance, 1e-12);
  }
}

}  // namespace
}  // namespace flatslide
