// convex_hull, is_convex_ccw and point_segment_distance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::expect_same_vertices;
using testing::l_shape;
using testing::unit_square;
using testing::unit_square_cw;

struct HullRow {
  std::string name;
  std::vector<Vec2> points;
  Polygon want;  // from the lowest-x (then lowest-y) point, counter-clockwise
};

TEST(GeometryHullTest, ConvexHullKeepsTheCornersCounterClockwise) {
  const std::vector<HullRow> rows = {
      {"square corners shuffled with an interior point",
       {{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0}, {0, 1}}, unit_square()},
      {"clockwise square: comes back counter-clockwise", unit_square_cw(), unit_square()},
      {"a point on an edge is dropped (collinear)", {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}},
       unit_square()},
      {"repeated points count once", {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 0}},
       {{0, 0}, {1, 0}, {0, 1}}},
      {"L-shape: its notch corner (1,1) is inside the hull", l_shape(),
       {{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 2}}},
      {"diamond corners", {{0, -1}, {-1, 0}, {0, 1}, {1, 0}}, {{-1, 0}, {0, -1}, {1, 0}, {0, 1}}},
      // Degenerate: the endpoints of the line.
      {"three collinear points along x: the two ends", {{0, 0}, {2, 0}, {1, 0}}, {{0, 0}, {2, 0}}},
      {"three collinear points along y: the two ends", {{0, 2}, {0, 0}, {0, 1}}, {{0, 0}, {0, 2}}},
      // Fewer than 3 distinct points: deduplicated and, as everywhere, sorted by x then y.
      {"two points: both, sorted", {{1, 1}, {0, 0}}, {{0, 0}, {1, 1}}},
      {"one point given twice: once", {{3, 4}, {3, 4}}, {{3, 4}}},
      {"no points: none", {}, {}},
  };
  for (const HullRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Polygon got = convex_hull(row.points);
    expect_same_vertices(got, row.want, 0);
    if (got.size() >= 3) {
      EXPECT_TRUE(is_convex_ccw(got));
    }
  }
}

struct ConvexRow {
  std::string name;
  Polygon poly;
  bool convex_ccw;
};

TEST(GeometryHullTest, IsConvexCcwNeedsAStrictLeftTurnAtEveryVertex) {
  const std::vector<ConvexRow> rows = {
      {"unit square", unit_square(), true},
      {"triangle", {{0, 0}, {1, 0}, {0, 1}}, true},
      {"the same square from another vertex", {{1, 1}, {0, 1}, {0, 0}, {1, 0}}, true},
      {"clockwise square", unit_square_cw(), false},
      {"L-shape: a right turn at (1,1)", l_shape(), false},
      {"a collinear vertex on an edge", {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}, false},
      {"a repeated vertex", {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, false},
      {"three collinear points", {{0, 0}, {1, 0}, {2, 0}}, false},
      {"two points", {{0, 0}, {1, 0}}, false},
      {"no points", {}, false},
  };
  for (const ConvexRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(is_convex_ccw(row.poly), row.convex_ccw);
  }
}

struct SegmentRow {
  std::string name;
  Vec2 p;
  Vec2 a;
  Vec2 b;
  double distance;
};

TEST(GeometryHullTest, PointSegmentDistanceMeasuresToTheNearestPointOfTheSegment) {
  const std::vector<SegmentRow> rows = {
      {"above the middle of [(0,0),(2,0)]: 1", {1, 1}, {0, 0}, {2, 0}, 1},
      {"on the segment: 0", {0.5, 0}, {0, 0}, {2, 0}, 0},
      {"beyond b along the line: to b, 1", {3, 0}, {0, 0}, {2, 0}, 1},
      {"before a, off the line: to a, 5 (3-4-5)", {-3, 4}, {0, 0}, {2, 0}, 5},
      {"above the middle of a diagonal: 1/sqrt2", {0, 1}, {0, 0}, {1, 1}, 1 / std::sqrt(2.0)},
      {"a degenerate segment a = b: to the point, 5", {3, 4}, {0, 0}, {0, 0}, 5},
  };
  for (const SegmentRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_NEAR(point_segment_distance(row.p, row.a, row.b), row.distance, 1e-12);
    EXPECT_NEAR(point_segment_distance(row.p, row.b, row.a), row.distance, 1e-12) << "b to a";
  }
}

}  // namespace
}  // namespace flatslide
