// The table guard's geometry (flatslide/table_guard.h): hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flatslide/table_guard.h"

namespace flatslide {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Rect kTable{-0.20, 0.20, -0.16, 0.16};  // the default 40 x 32 cm table

// Axis-aligned square of side `side` centred at (x, y), counter-clockwise.
Polygon square(double x, double y, double side = 0.04) {
  const double h = side / 2;
  return {{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}};
}

TEST(TableGuardGeometryTest, TableRoomIsTheDistanceToTheNearestLineAheadLessTheMargin) {
  EXPECT_NEAR(table_room(kTable, 0.006, {0.10, 0.0}, {1, 0}), 0.094, 1e-12);
  const double r = std::sqrt(0.5);
  // Toward the corner the y line (0.16 - 0.10 - 0.006 along y) is nearer.
  EXPECT_NEAR(table_room(kTable, 0.006, {0.10, 0.10}, {r, r}), 0.054 / r, 1e-12);
  EXPECT_EQ(table_room(kTable, 0.006, {0.197, 0.0}, {1, 0}), 0.0);  // already within the margin
}

TEST(TableGuardGeometryTest, ContactDistanceOfSquaresInARowAndBeside) {
  // Gap 2 cm between faces along x.
  EXPECT_NEAR(contact_distance(square(0, 0), square(0.06, 0), {1, 0}), 0.02, 1e-12);
  // Moving away, or passing 1 cm clear beside it: never.
  EXPECT_EQ(contact_distance(square(0, 0), square(0.06, 0), {-1, 0}), kInf);
  EXPECT_EQ(contact_distance(square(0, 0), square(0.06, 0.05), {1, 0}), kInf);
  // Overlapping: 0. Diagonal: a corner meets the other's corner after
  // 2 cm along x and 2 cm along y, sqrt(2) * 2 cm of travel.
  EXPECT_EQ(contact_distance(square(0, 0), square(0.02, 0), {1, 0}), 0.0);
  const double r = std::sqrt(0.5);
  EXPECT_NEAR(contact_distance(square(0, 0), square(0.06, 0.06), {r, r}), 0.02 / r, 1e-12);
}

TEST(TableGuardGeometryTest, ShovesPropagateAlongAChain) {
  // Mover at 0, then squares 2 cm and 2 + 3 cm further (faces), and one
  // out of the way.
  const std::vector<Polygon> f = {square(0, 0), square(0.06, 0), square(0.13, 0),
                                  square(0.0, 0.10)};
  const std::vector<double> s = shove_start(f, 0, {1, 0}, /*slack=*/0);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_NEAR(s[1], 0.02, 1e-12);
  EXPECT_NEAR(s[2], 0.05, 1e-12);
  EXPECT_EQ(s[3], kInf);
  // With 5 mm of slack every hop counts as 5 mm sooner.
  const std::vector<double> t = shove_start(f, 0, {1, 0}, 0.005);
  EXPECT_NEAR(t[2], 0.04, 1e-12);
}

TEST(TableGuardGeometryTest, AGrazeBelowTheMinimumOverlapIsNoShove) {
  // Offset 3.5 cm across a 4 cm square: they overlap by 5 mm across x.
  const std::vector<Polygon> f = {square(0, 0), square(0.06, 0.035)};
  EXPECT_NEAR(across_overlap(f[0], f[1], {1, 0}), 0.005, 1e-12);
  EXPECT_NEAR(across_overlap(square(0, 0), square(0, 0.10), {1, 0}), -0.06, 1e-12);
  EXPECT_NEAR(shove_start(f, 0, {1, 0}, 0, /*min_overlap=*/0.004)[1], 0.02, 1e-12);
  EXPECT_EQ(shove_start(f, 0, {1, 0}, 0, /*min_overlap=*/0.01)[1], kInf);
}

TEST(TableGuardGeometryTest, GuardedDistanceStopsWhenTheFrontObjectReachesTheMargin) {
  // Mover centred at x = 0.02, obstacle centred at 0.10 (face gap 4 cm):
  // the obstacle starts at travel 0.04 and may move 0.20 - 0.006 - 0.10.
  const std::vector<Polygon> f = {square(0.02, 0), square(0.10, 0)};
  const std::vector<Vec2> c = {{0.02, 0}, {0.10, 0}};
  EXPECT_NEAR(guarded_distance(f, c, 0, {1, 0}, 0.15, kTable, 0.006, 0), 0.04 + 0.094, 1e-12);
  // A drag that ends before the contact is not limited by the obstacle.
  EXPECT_NEAR(guarded_distance(f, c, 0, {1, 0}, 0.03, kTable, 0.006, 0), 0.03, 1e-12);
  // Sideways (toward y_max) the obstacle is not in the path: the mover's
  // own room decides.
  EXPECT_NEAR(guarded_distance(f, c, 0, {0, 1}, 0.20, kTable, 0.006, 0), 0.154, 1e-12);
}

}  // namespace
}  // namespace flatslide
