// norm, apply, transformed and translated: rigid motions of the table plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "shapes.h"

namespace flatslide {
namespace {

using testing::expect_same_vertices;
using testing::unit_square;

constexpr double kPi = std::numbers::pi;

struct ApplyRow {
  std::string name;
  Pose2 pose;
  Vec2 p;
  Vec2 want;
};

TEST(GeometryPoseTest, ApplyRotatesCounterClockwiseThenTranslates) {
  const std::vector<ApplyRow> rows = {
      {"identity", {0, 0, 0}, {0.3, -0.2}, {0.3, -0.2}},
      {"translation only", {1, 2, 0}, {0.3, -0.2}, {1.3, 1.8}},
      {"quarter turn: x axis to y axis", {0, 0, kPi / 2}, {1, 0}, {0, 1}},
      {"quarter turn: y axis to -x", {0, 0, kPi / 2}, {0, 1}, {-1, 0}},
      {"clockwise quarter turn: x axis to -y", {0, 0, -kPi / 2}, {1, 0}, {0, -1}},
      {"half turn then (1,1): (2,3) to (-1,-2)", {1, 1, kPi}, {2, 3}, {-1, -2}},
      // (1,0) turned 45 degrees is (1,1)/sqrt2, then moved by (0.5,0).
      {"eighth turn then (0.5,0)", {0.5, 0, kPi / 4}, {1, 0},
       {0.5 + 1 / std::sqrt(2.0), 1 / std::sqrt(2.0)}},
      {"the origin goes to the pose's position", {-0.1, 0.2, 1.3}, {0, 0}, {-0.1, 0.2}},
  };
  for (const ApplyRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Vec2 got = apply(row.pose, row.p);
    EXPECT_NEAR(got.x, row.want.x, 1e-12);
    EXPECT_NEAR(got.y, row.want.y, 1e-12);
  }
}

struct NormRow {
  std::string name;
  Vec2 v;
  double norm;
};

TEST(GeometryPoseTest, NormIsTheEuclideanLength) {
  const std::vector<NormRow> rows = {
      {"zero", {0, 0}, 0},
      {"3-4-5", {3, -4}, 5},
      {"no overflow for large components: hypot", {3e200, 4e200}, 5e200},
  };
  for (const NormRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_DOUBLE_EQ(norm(row.v), row.norm);
  }
}

struct TransformRow {
  std::string name;
  Pose2 pose;
  Polygon want;
};

TEST(GeometryPoseTest, TransformedMovesEveryVertexAndKeepsAreaAndOrientation) {
  const std::vector<TransformRow> rows = {
      {"identity", {0, 0, 0}, unit_square()},
      {"moved by (2,-1)", {2, -1, 0}, {{2, -1}, {3, -1}, {3, 0}, {2, 0}}},
      // (x, y) -> (-y, x), then + (1, 0).
      {"quarter turn then (1,0)", {1, 0, kPi / 2}, {{1, 0}, {1, 1}, {0, 1}, {0, 0}}},
  };
  for (const TransformRow& row : rows) {
    SCOPED_TRACE(row.name);
    const Polygon got = transformed(unit_square(), row.pose);
    expect_same_vertices(got, row.want, 1e-12);
    EXPECT_NEAR(signed_area(got), 1, 1e-12);
  }
}

TEST(GeometryPoseTest, TranslatedIsTransformedWithoutARotation) {
  const Polygon got = translated(unit_square(), {0.25, -0.5});
  expect_same_vertices(got, transformed(unit_square(), {0.25, -0.5, 0}), 0);
  expect_same_vertices(got, {{0.25, -0.5}, {1.25, -0.5}, {1.25, 0.5}, {0.25, 0.5}}, 0);
  EXPECT_TRUE(translated({}, {1, 1}).empty());
}

}  // namespace
}  // namespace flatslide
