// signed_area, area, centroid and area_moments against hand-computed values.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::diamond;
using testing::l_shape;
using testing::unit_square;
using testing::unit_square_cw;

struct AreaRow {
  std::string name;
  Polygon poly;
  double signed_area;
};

TEST(GeometryAreaTest, SignedAreaIsPositiveCounterClockwiseAndZeroForDegeneratePolygons) {
  const std::vector<AreaRow> rows = {
      {"unit square ccw: 1", unit_square(), 1.0},
      {"unit square cw: -1", unit_square_cw(), -1.0},
      {"diamond |x|+|y|<=1: side sqrt2, 2", diamond(), 2.0},
      {"L-shape: 2x2 less a 1x1 corner, 3", l_shape(), 3.0},
      {"triangle (0,0) (4,0) (0,3): 4*3/2 = 6", {{0, 0}, {4, 0}, {0, 3}}, 6.0},
      {"same triangle cw: -6", {{0, 0}, {0, 3}, {4, 0}}, -6.0},
      {"no vertices: 0", {}, 0.0},
      {"one vertex: 0", {{1, 2}}, 0.0},
      {"a segment there and back: 0", {{0, 0}, {1, 1}}, 0.0},
      {"three collinear vertices: 0", {{0, 0}, {1, 0}, {2, 0}}, 0.0},
      {"a repeated vertex adds nothing: square with (1,0) twice, 1",
       {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0},
  };
  for (const AreaRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_NEAR(signed_area(row.poly), row.signed_area, 1e-12);
    EXPECT_NEAR(area(row.poly), std::abs(row.signed_area), 1e-12);
  }
}

struct MomentsRow {
  std::string name;
  Polygon poly;
  Vec2 centroid;
  AreaMoments moments;  // about the centroid
  double tol;
};

TEST(GeometryMomentsTest, CentroidAndSecondMomentsMatchTheClosedForms) {
  const std::vector<MomentsRow> rows = {
      // Rectangle b x h: Ixx = b h^3/12, Iyy = h b^3/12, Ixy = 0.
      {"unit square: centre (0.5,0.5), 1/12, 1/12, 0", unit_square(), {0.5, 0.5},
       {1.0 / 12, 1.0 / 12, 0}, 1e-12},
      // Orientation must not flip the sign of the moments.
      {"unit square cw: as ccw", unit_square_cw(), {0.5, 0.5}, {1.0 / 12, 1.0 / 12, 0}, 1e-12},
      // b = 2 along x, h = 1: Ixx = 2*1/12 = 1/6, Iyy = 1*8/12 = 2/3; listed from (2,1).
      {"2x1 rectangle from another vertex: (1,0.5), 1/6, 2/3, 0",
       {{2, 1}, {0, 1}, {0, 0}, {2, 0}}, {1, 0.5}, {1.0 / 6, 2.0 / 3, 0}, 1e-12},
      // Moments about the centroid do not move with the polygon.
      {"unit square at (10,-5): (10.5,-4.5), 1/12, 1/12, 0",
       {{10, -5}, {11, -5}, {11, -4}, {10, -4}}, {10.5, -4.5}, {1.0 / 12, 1.0 / 12, 0}, 1e-9},
      // Side s = sqrt2: s^4/12 = 1/3 about every axis through the centre.
      {"diamond: (0,0), 1/3, 1/3, 0", diamond(), {0, 0}, {1.0 / 3, 1.0 / 3, 0}, 1e-12},
      // Right triangle, legs a=3 (x), b=6 (y): centroid (a/3,b/3) = (1,2);
      // Ixx = a b^3/36 = 18, Iyy = b a^3/36 = 4.5, Ixy = -a^2 b^2/72 = -4.5.
      {"right triangle legs 3 and 6: (1,2), 18, 4.5, -4.5", {{0, 0}, {3, 0}, {0, 6}}, {1, 2},
       {18, 4.5, -4.5}, 1e-9},
      // [0,2]x[0,1] (A 2, c (1,0.5)) + [0,1]x[1,2] (A 1, c (0.5,1.5)): c = (5/6,5/6).
      // About the origin: int y^2 = 2/3 + 7/3 = 3, int xy = 1 + 0.75 = 1.75;
      // shifted: Ixx = 3 - 3*(5/6)^2 = 11/12 = Iyy, Ixy = 1.75 - 3*(25/36) = -1/3.
      {"L-shape: (5/6,5/6), 11/12, 11/12, -1/3", l_shape(), {5.0 / 6, 5.0 / 6},
       {11.0 / 12, 11.0 / 12, -1.0 / 3}, 1e-12},
  };
  for (const MomentsRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Vec2 c = centroid(row.poly);
    EXPECT_NEAR(c.x, row.centroid.x, row.tol);
    EXPECT_NEAR(c.y, row.centroid.y, row.tol);
    const AreaMoments m = area_moments(row.poly);
    EXPECT_NEAR(m.ixx, row.moments.ixx, row.tol);
    EXPECT_NEAR(m.iyy, row.moments.iyy, row.tol);
    EXPECT_NEAR(m.ixy, row.moments.ixy, row.tol);
  }
}

}  // namespace
}  // namespace flatslide
