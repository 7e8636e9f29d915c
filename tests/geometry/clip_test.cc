// clip_halfplane and clip_rect: the part kept, its area and where it lies.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::diamond;
using testing::unit_square;
using testing::unit_square_cw;
using testing::u_shape;

struct HalfplaneRow {
  std::string name;
  Polygon poly;
  Vec2 n;
  double c;
  double signed_area;
  size_t vertices;
  std::optional<Vec2> centroid;  // when the area is positive
};

TEST(GeometryClipTest, ClipHalfplaneKeepsTheSideBelowTheLine) {
  const std::vector<HalfplaneRow> rows = {
      {"unit square by x <= 0.5: [0,0.5]x[0,1], area 0.5", unit_square(), {1, 0}, 0.5, 0.5, 4,
       Vec2{0.25, 0.5}},
      {"unit square by x >= 0.25 (n=(-1,0), c=-0.25): area 0.75, centre (0.625,0.5)",
       unit_square(), {-1, 0}, -0.25, 0.75, 4, Vec2{0.625, 0.5}},
      // n is not normalised: 2x <= 1 is x <= 0.5.
      {"unit square by 2x <= 1: as x <= 0.5", unit_square(), {2, 0}, 1, 0.5, 4,
       Vec2{0.25, 0.5}},
      {"unit square by x <= 2: contained, unchanged", unit_square(), {1, 0}, 2, 1, 4,
       Vec2{0.5, 0.5}},
      {"unit square by x <= -1: empty intersection", unit_square(), {1, 0}, -1, 0, 0,
       std::nullopt},
      // The left edge lies on the line: both its ends are kept, nothing else.
      {"unit square by x <= 0: touches along an edge, 2 vertices, area 0", unit_square(),
       {1, 0}, 0, 0, 2, std::nullopt},
      {"unit square by x + y <= 0: touches at a corner, 1 vertex, area 0", unit_square(),
       {1, 1}, 0, 0, 1, std::nullopt},
      // (1,0) and (0,1) lie on the line and are kept once each; (1,1) goes.
      {"unit square by x + y <= 1: triangle, area 0.5, centre (1/3,1/3)", unit_square(),
       {1, 1}, 1, 0.5, 3, Vec2{1.0 / 3, 1.0 / 3}},
      {"cw unit square by x <= 0.5: stays clockwise, signed area -0.5", unit_square_cw(),
       {1, 0}, 0.5, -0.5, 4, Vec2{0.25, 0.5}},
      {"triangle with its apex on y <= 1: unchanged, area 0.5", {{0, 0}, {1, 0}, {0.5, 1}},
       {0, 1}, 1, 0.5, 3, Vec2{0.5, 1.0 / 3}},
      // The diamond's right corner (1,0) is cut at x = 0.5: loses a triangle of
      // base 1 (y in [-0.5,0.5]) and height 0.5, area 0.25; 2 - 0.25 = 1.75.
      {"diamond by x <= 0.5: area 1.75, 5 vertices", diamond(), {1, 0}, 0.5, 1.75, 5,
       std::nullopt},
      // Both prongs [0,1]x[1.5,2] and [2,3]x[1.5,2] (area 0.5 each) survive,
      // joined by zero-area bridges along y = 1.5: 8 vertices, centre (1.5,1.75).
      {"U-shape by y >= 1.5: two prongs, area 1", u_shape(), {0, -1}, -1.5, 1.0, 8,
       Vec2{1.5, 1.75}},
      {"no vertices: stays empty", {}, {1, 0}, 0, 0, 0, std::nullopt},
  };
  for (const HalfplaneRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Polygon got = clip_halfplane(row.poly, row.n, row.c);
    EXPECT_EQ(got.size(), row.vertices);
    EXPECT_NEAR(signed_area(got), row.signed_area, 1e-12);
    for (const Vec2& p : got) EXPECT_LE(dot(row.n, p), row.c + 1e-12);
    if (row.centroid) {
      const Vec2 c = centroid(got);
      EXPECT_NEAR(c.x, row.centroid->x, 1e-12);
      EXPECT_NEAR(c.y, row.centroid->y, 1e-12);
    }
  }
}

struct RectRow {
  std::string name;
  Polygon poly;
  Rect rect;
  double area;
};

TEST(GeometryClipTest, ClipRectKeepsOnlyWhatLiesInsideTheRectangle) {
  const std::vector<RectRow> rows = {
      {"unit square by [0.25,0.75]^2: the rectangle, 0.25", unit_square(),
       {0.25, 0.75, 0.25, 0.75}, 0.25},
      {"unit square by [-1,2]^2: contained, 1", unit_square(), {-1, 2, -1, 2}, 1},
      {"unit square by [0.5,3]x[-1,0.5]: a quarter, 0.25", unit_square(), {0.5, 3, -1, 0.5},
       0.25},
      {"unit square by [2,3]^2: disjoint, 0", unit_square(), {2, 3, 2, 3}, 0},
      {"unit square by [1,2]x[0,1]: shares an edge, 0", unit_square(), {1, 2, 0, 1}, 0},
      // The rectangle's corners (+-0.5,+-0.5) lie on |x|+|y| = 1.
      {"diamond by [-0.5,0.5]^2: corners on its edges, 1", diamond(), {-0.5, 0.5, -0.5, 0.5}, 1},
      {"diamond by [0,2]^2: triangle (0,0) (1,0) (0,1), 0.5", diamond(), {0, 2, 0, 2}, 0.5},
      // The base [0,3]x[0,1] (3) plus both prongs up to y = 1.25 (2 x 0.25).
      {"U-shape by [0,3]x[0,1.25]: 3 + 0.5 = 3.5", u_shape(), {0, 3, 0, 1.25}, 3.5},
  };
  for (const RectRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Polygon got = clip_rect(row.poly, row.rect);
    EXPECT_NEAR(area(got), row.area, 1e-12);
    for (const Vec2& p : got) {
      EXPECT_GE(p.x, row.rect.x_min - 1e-12);
      EXPECT_LE(p.x, row.rect.x_max + 1e-12);
      EXPECT_GE(p.y, row.rect.y_min - 1e-12);
      EXPECT_LE(p.y, row.rect.y_max + 1e-12);
    }
  }
}

}  // namespace
}  // namespace flatslide
