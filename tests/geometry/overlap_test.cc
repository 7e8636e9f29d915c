// convex_overlap, rects_overlap, bounding_rect and Rect's own queries.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::diamond;
using testing::unit_square;

Polygon square_at(double x, double y, double side = 1) {
  return translated({{0, 0}, {side, 0}, {side, side}, {0, side}}, {x, y});
}

struct OverlapRow {
  std::string name;
  Polygon a;
  Polygon b;
  double margin;
  bool overlap;
};

TEST(GeometryOverlapTest, ConvexOverlapFindsASeparatingEdgeAxisWhenThereIsOne) {
  const std::vector<OverlapRow> rows = {
      {"identical squares", unit_square(), unit_square(), 0, true},
      {"half-shifted squares", unit_square(), square_at(0.5, 0.5), 0, true},
      {"small square inside a big one: containment", square_at(-1, -1, 3), square_at(0.25, 0.25, 0.5),
       0, true},
      {"squares 0.5 apart along x", unit_square(), square_at(1.5, 0), 0, false},
      {"squares 0.5 apart along y", unit_square(), square_at(0, -1.5), 0, false},
      {"squares sharing the edge x = 1: touching counts", unit_square(), square_at(1, 0), 0, true},
      {"squares sharing the corner (1,1): touching counts", unit_square(), square_at(1, 1), 0, true},
      {"gap 0.25 within margin 0.5", unit_square(), square_at(1.25, 0), 0.5, true},
      {"gap 0.25 beyond margin 0.125", unit_square(), square_at(1.25, 0), 0.125, false},
      // Bounding boxes overlap; only the diamond's edge normal (1,1)/sqrt2
      // separates: the square's corner (0.6,0.6) has x + y = 1.2 > 1.
      {"diamond and a square off its edge, boxes overlapping", diamond(), square_at(0.6, 0.6), 0,
       false},
      {"diamond and a square across its edge (corner x + y = 0.8)", diamond(), square_at(0.4, 0.4),
       0, true},
      // Corner to corner the margin acts along each edge normal, not as a
      // Euclidean distance: 0.1 apart on x and on y is 0.141 apart, yet a
      // 0.12 margin counts it as overlapping.
      {"corners 0.1 apart on x and y, no margin", unit_square(), square_at(1.1, 1.1), 0, false},
      {"corners 0.141 apart count within margin 0.12", unit_square(), square_at(1.1, 1.1), 0.12,
       true},
      // Degenerate polygons: a zero-length edge has no normal and must not
      // count as a separating axis.
      {"a point inside the square", {{0.5, 0.5}}, unit_square(), 0, true},
      {"a square listing (1,0) twice, half-shifted against another",
       {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, square_at(0.5, 0.5), 0, true},
      {"a square listing (1,0) twice, 0.5 apart from another",
       {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, square_at(1.5, 0), 0, false},
      {"a point beyond the square's corner", {{2, 2}}, unit_square(), 0, false},
      {"a segment crossing the square", {{-1, 0.5}, {2, 0.5}}, unit_square(), 0, true},
      {"a segment passing above the square", {{-1, 1.5}, {2, 1.5}}, unit_square(), 0, false},
  };
  for (const OverlapRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(convex_overlap(row.a, row.b, row.margin), row.overlap);
    EXPECT_EQ(convex_overlap(row.b, row.a, row.margin), row.overlap) << "swapped";
  }
}

struct RectsRow {
  std::string name;
  Rect a;
  Rect b;
  double margin;
  bool overlap;
};

TEST(GeometryOverlapTest, RectsOverlapCountsTouchingAndGapsWithinTheMargin) {
  // Rect is {x_min, x_max, y_min, y_max}; margins are powers of two so the
  // boundary rows compare exactly.
  const std::vector<RectsRow> rows = {
      {"crossing", {0, 1, 0, 1}, {0.5, 2, 0.5, 2}, 0, true},
      {"containment", {0, 4, 0, 4}, {1, 2, 1, 2}, 0, true},
      {"apart along x only", {0, 1, 0, 1}, {2, 3, 0, 1}, 0, false},
      {"apart along y only", {0, 1, 0, 1}, {0, 1, 2, 3}, 0, false},
      {"touching at x = 1", {0, 1, 0, 1}, {1, 2, 0, 1}, 0, true},
      {"gap 0.25 equal to the margin", {0, 1, 0, 1}, {1.25, 2, 0, 1}, 0.25, true},
      {"gap 0.25 above margin 0.125", {0, 1, 0, 1}, {1.25, 2, 0, 1}, 0.125, false},
      {"gap 0.25 on x and y, margin 0.25", {0, 1, 0, 1}, {1.25, 2, 1.25, 2}, 0.25, true},
  };
  for (const RectsRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(rects_overlap(row.a, row.b, row.margin), row.overlap);
    EXPECT_EQ(rects_overlap(row.b, row.a, row.margin), row.overlap) << "swapped";
  }
}

struct BoundsRow {
  std::string name;
  Polygon poly;
  Rect want;
};

TEST(GeometryOverlapTest, BoundingRectSpansTheExtremeVertices) {
  const std::vector<BoundsRow> rows = {
      {"unit square", unit_square(), {0, 1, 0, 1}},
      {"diamond: [-1,1]^2", diamond(), {-1, 1, -1, 1}},
      {"triangle (0,0) (4,0) (1,-3)", {{0, 0}, {4, 0}, {1, -3}}, {0, 4, -3, 0}},
      {"one point: a zero-size rect", {{2, -1}}, {2, 2, -1, -1}},
  };
  for (const BoundsRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Rect r = bounding_rect(row.poly);
    EXPECT_EQ(r.x_min, row.want.x_min);
    EXPECT_EQ(r.x_max, row.want.x_max);
    EXPECT_EQ(r.y_min, row.want.y_min);
    EXPECT_EQ(r.y_max, row.want.y_max);
    for (const Vec2& p : row.poly) EXPECT_TRUE(r.contains(p));
  }
}

TEST(GeometryOverlapTest, TheBoundingRectOfNoVerticesContainsNothing) {
  const Rect r = bounding_rect({});
  EXPECT_FALSE(r.contains({0, 0}));
  EXPECT_LT(r.width(), 0);
  EXPECT_LT(r.height(), 0);
}

struct ContainsRow {
  std::string name;
  Vec2 p;
  bool inside;
};

TEST(GeometryOverlapTest, RectContainsItsClosedInterior) {
  const Rect r{-1, 2, 0, 0.5};  // width 3, height 0.5
  EXPECT_EQ(r.width(), 3);
  EXPECT_EQ(r.height(), 0.5);
  const std::vector<ContainsRow> rows = {
      {"inside", {0, 0.25}, true},
      {"on the left edge", {-1, 0.25}, true},
      {"at the top right corner", {2, 0.5}, true},
      {"just left", {-1.001, 0.25}, false},
      {"just above", {0, 0.501}, false},
      {"below", {0, -0.1}, false},
  };
  for (const ContainsRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(r.contains(row.p), row.inside);
  }
}

}  // namespace
}  // namespace flatslide
