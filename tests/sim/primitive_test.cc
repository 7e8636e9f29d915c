#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flatslide/simulator.h"
#include "sim_fixtures.h"

namespace flatslide {
namespace {

using testing::make_object;
using testing::one_object_scene;

constexpr double kPi = std::numbers::pi;

class ShapeFollowsPusher : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(ShapeFollowsPusher, ObjectEndsWithinFewMillimetresOfThePadPath) {
  for (double angle : {0.0, kPi / 2, 3 * kPi / 4}) {
    Simulator sim(SimConfig{}, one_object_scene(GetParam(), -0.03, -0.03, 0.4));
    const ObjectState before = sim.object_states()[0];
    const PrimitiveReport r = sim.slide({/*object=*/0, /*distance=*/0.10, angle});
    ASSERT_TRUE(r.executed) << r.rejected_reason;
    EXPECT_TRUE(r.warnings.empty());
    const ObjectState after = sim.object_states()[0];
    const double ex = after.pose.x - (before.pose.x + 0.10 * std::cos(angle));
    const double ey = after.pose.y - (before.pose.y + 0.10 * std::sin(angle));
    EXPECT_LT(std::hypot(ex, ey), 0.004) << shape_name(GetParam()) << " angle " << angle;
    EXPECT_LT(std::abs(after.pose.yaw - before.pose.yaw), 0.05);
    EXPECT_FALSE(after.fell);
  }
}

INSTANTIATE_TEST_SUITE_P(AllShapes, ShapeFollowsPusher, ::testing::ValuesIn(kAllShapeKinds),
                         [](const auto& info) { return std::string(shape_name(info.param)); });

// The physics of falling, without the table guard that would stop the pad
// short of the edge.
SimConfig unguarded() {
  SimConfig c;
  c.primitive.keep_on_table = false;
  return c;
}

// Slides an object along +x so its centroid ends `end_offset` metres from
// the x_max edge (positive: past the edge) and returns its final state.
ObjectState slide_to_edge(ShapeKind kind, double end_offset) {
  const TableSpec table;
  const double start_x = table.size_x / 2 - 0.10;
  Simulator sim(unguarded(), one_object_scene(kind, start_x, 0.0));
  const double x0 = sim.object_states()[0].pose.x;
  sim.slide({0, table.size_x / 2 + end_offset - x0, 0.0});
  return sim.object_states()[0];
}

TEST(FallTest, ObjectWithCentreOfMassOnTheTableStays) {
  for (ShapeKind kind : kAllShapeKinds) {
    const ObjectState s = slide_to_edge(kind, -0.008);
    EXPECT_FALSE(s.fell) << shape_name(kind);
    EXPECT_GT(s.z, 0.0) << shape_name(kind);
  }
}

TEST(FallTest, ObjectWithCentreOfMassPastTheEdgeFalls) {
  for (ShapeKind kind : kAllShapeKinds) {
    EXPECT_TRUE(slide_to_edge(kind, 0.008).fell) << shape_name(kind);
  }
}

// The centre of mass decides at any yaw, which needs support along every
// edge that crosses the table edge (a model with table contacts on only some
// edges let triangles with the centre 2-4 mm inside tip over at most yaws).
TEST(FallTest, CentreOfMassDecidesAtEveryYaw) {
  const TableSpec table;
  const double edge = table.size_x / 2;
  for (ShapeKind kind : kAllShapeKinds) {
    for (double yaw : {0.4, 1.0, 1.6, 2.6}) {
      for (double offset : {-0.004, 0.004}) {  // m, planned centroid end past x_max
        Simulator sim(unguarded(), one_object_scene(kind, edge - 0.10, 0.0, yaw));
        const double x0 = sim.object_states()[0].pose.x;
        sim.slide({0, edge + offset - x0, 0.0});
        EXPECT_EQ(sim.object_states()[0].fell, offset > 0)
            << shape_name(kind) << " yaw " << yaw << ", centroid planned " << offset * 1000
            << " mm past the edge";
      }
    }
  }
}

// The table guard: a 15 cm slide at the x_max edge, started 10 cm inside,
// ends its pad path edge_margin inside the edge, and the object (which lags
// the pad by 1-2 mm) stays on the table at every shape.
TEST(TableGuardTest, ASlideAtAnEdgeStopsEdgeMarginInside) {
  const SimConfig config;
  ASSERT_TRUE(config.primitive.keep_on_table);
  const double edge = TableSpec{}.size_x / 2, margin = config.primitive.edge_margin;
  for (ShapeKind kind : kAllShapeKinds) {
    Simulator sim(config, one_object_scene(kind, edge - 0.10, 0.0));
    const double x0 = sim.object_states()[0].pose.x;
    const PrimitiveReport r = sim.slide({0, 0.15, 0.0});
    ASSERT_TRUE(r.executed) << shape_name(kind);
    EXPECT_TRUE(r.clipped && r.table_clipped);
    EXPECT_NEAR(r.path_end.x, edge - margin, 1e-12);
    EXPECT_NEAR(r.executed_distance, edge - margin - x0, 1e-12);
    const ObjectState after = sim.object_states()[0];
    EXPECT_FALSE(after.fell) << shape_name(kind);
    EXPECT_LE(after.pose.x, edge - margin + 0.001) << shape_name(kind);
    EXPECT_GE(after.pose.x, edge - margin - 0.004) << shape_name(kind);
  }
}

// Toward a corner the nearer line decides; away from every edge nothing is
// clipped; a start already within the margin moving outward drags 0 m.
TEST(TableGuardTest, TheNearestLineInTheDirectionDecides) {
  const SimConfig config;
  const TableSpec table;
  const double margin = config.primitive.edge_margin;
  Simulator corner(config, one_object_scene(ShapeKind::kRectangle, 0.12, 0.08));
  const double x0 = corner.object_states()[0].pose.x, y0 = corner.object_states()[0].pose.y;
  const PrimitiveReport c = corner.slide({0, 0.15, kPi / 4});
  ASSERT_TRUE(c.executed);
  const double room = std::min(table.size_x / 2 - x0, table.size_y / 2 - y0) - margin;
  EXPECT_NEAR(c.executed_distance, room * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(c.table_clipped);

  Simulator away(config, one_object_scene(ShapeKind::kRectangle, 0.12, 0.0));
  const PrimitiveReport a = away.slide({0, 0.10, kPi});
  EXPECT_FALSE(a.clipped);
  EXPECT_NEAR(a.executed_distance, 0.10, 1e-12);

  Simulator at_edge(config, one_object_scene(ShapeKind::kRectangle, table.size_x / 2 - margin / 2,
                                             0.0));
  const PrimitiveReport z = at_edge.slide({0, 0.05, 0.0});
  ASSERT_TRUE(z.executed);
  EXPECT_EQ(z.executed_distance, 0.0);
  EXPECT_TRUE(z.table_clipped);
  EXPECT_FALSE(at_edge.object_states()[0].fell);
}

// The guard bounds the pad, so a press-and-drag is guarded the same way.
TEST(TableGuardTest, PressAndDragIsGuardedToo) {
  const SimConfig config;
  Simulator sim(config, one_object_scene(ShapeKind::kRectangle, 0.12, 0.0));
  const PrimitiveReport r = sim.press_and_drag({{0.13, 0.0}, 0.15, 0.0});
  ASSERT_TRUE(r.executed);
  EXPECT_TRUE(r.table_clipped);
  EXPECT_NEAR(r.path_end.x, TableSpec{}.size_x / 2 - config.primitive.edge_margin, 1e-12);
  EXPECT_FALSE(sim.object_states()[0].fell);
}

// With guard_shoved, a target pushed at x_max through an obstacle in its
// path stops when the obstacle's centroid reaches the margin: nothing falls.
// Without it (the table guard alone) the obstacle is shoved off.
TEST(TableGuardTest, GuardShovedKeepsAnObstacleInThePathOnTheTable) {
  Scene s;
  s.objects.push_back(testing::make_object(ShapeKind::kRectangle, 0.06, 0.0, 0, true, 0.05, 0.05));
  s.objects.push_back(testing::make_object(ShapeKind::kRectangle, 0.125, 0.0, 0, false, 0.05, 0.05));
  for (bool shoved : {false, true}) {
    SimConfig config;
    config.primitive.guard_shoved = shoved;
    Simulator sim(config, s);
    const PrimitiveReport r = sim.slide({0, 0.15, 0.0});
    ASSERT_TRUE(r.executed);
    EXPECT_EQ(r.shove_clipped, shoved);
    EXPECT_EQ(sim.object_states()[1].fell, !shoved) << "guard_shoved " << shoved;
    EXPECT_FALSE(sim.object_states()[0].fell);
  }
}

TEST(ReachTest, PressPointOutOfReachIsRejectedAndChangesNothing) {
  SimConfig config;
  config.workspace.robot_base = {0.0, -0.7};  // far away: nothing in reach
  Simulator sim(config, one_object_scene(ShapeKind::kRectangle, 0.0, 0.0));
  const SimState before = sim.save();
  const PrimitiveReport r = sim.slide({0, 0.1, 0.0});
  EXPECT_FALSE(r.executed);
  EXPECT_NE(r.rejected_reason.find("beyond the usable reach"), std::string::npos);
  EXPECT_EQ(sim.save().qpos, before.qpos);
}

TEST(ReachTest, PathLeavingTheReachIsClippedToStayInside) {
  SimConfig config;
  Simulator sim(config, one_object_scene(ShapeKind::kRectangle, 0.0, 0.0));
  const PrimitiveReport r = sim.slide({0, 0.15, kPi / 2});  // toward y_max, away from base
  ASSERT_TRUE(r.executed);
  const double end_reach = norm(r.path_end - config.workspace.robot_base);
  if (r.clipped) {
    EXPECT_NEAR(end_reach, config.workspace.usable_reach(), 1e-9);
  } else {
    EXPECT_LE(end_reach, config.workspace.usable_reach());
  }
  config.workspace.reach_radius = 0.30;  // now the path must be clipped
  Simulator near(config, one_object_scene(ShapeKind::kRectangle, 0.0, 0.0));
  const PrimitiveReport c = near.slide({0, 0.15, kPi / 2});
  ASSERT_TRUE(c.executed);
  EXPECT_TRUE(c.clipped);
  EXPECT_NEAR(norm(c.path_end - config.workspace.robot_base), 0.28, 1e-9);
  EXPECT_LT(c.executed_distance, 0.15);
}

TEST(PrimitiveTest, DistanceIsClampedToTheConfiguredMaximum) {
  Simulator sim(SimConfig{}, one_object_scene(ShapeKind::kDisc, -0.1, 0.0));
  const PrimitiveReport r = sim.slide({0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(r.executed_distance, SimConfig{}.primitive.d_max);
}

TEST(PrimitiveTest, NonFiniteArgumentsAreRejected) {
  Simulator sim(SimConfig{}, one_object_scene(ShapeKind::kDisc, 0.0, 0.0));
  EXPECT_FALSE(sim.slide({0, std::nan(""), 0.0}).executed);
  EXPECT_FALSE(sim.slide({0, 0.1, INFINITY}).executed);
  EXPECT_FALSE(sim.slide({3, 0.1, 0.0}).executed);
  EXPECT_FALSE(sim.press_and_drag({{NAN, 0.0}, 0.1, 0.0}).executed);
}

TEST(PrimitiveTest, SlidingOneObjectShovesTheNeighbourInItsPath) {
  Scene scene;
  scene.objects.push_back(make_object(ShapeKind::kRectangle, -0.10, 0.0));
  scene.objects.push_back(make_object(ShapeKind::kRectangle, -0.03, 0.0));
  Simulator sim(SimConfig{}, scene);
  sim.slide({0, 0.10, 0.0});
  const auto s = sim.object_states();
  EXPECT_GT(s[1].pose.x, 0.0);  // pushed forward by at least 3 cm
  EXPECT_FALSE(s[1].fell);
}

TEST(PrimitiveTest, PressOnAnObjectAwayFromItsCentreDragsIt) {
  Simulator sim(SimConfig{}, one_object_scene(ShapeKind::kRectangle, 0.0, 0.0));
  const PrimitiveReport r = sim.press_and_drag({{0.01, 0.005}, 0.08, 0.0});
  EXPECT_EQ(r.pressed_object, 0);
  EXPECT_NEAR(sim.object_states()[0].pose.x, 0.08, 0.005);
}

TEST(PrimitiveTest, PressOnEmptyTableMovesNothingFarAway) {
  Simulator sim(SimConfig{}, one_object_scene(ShapeKind::kRectangle, 0.12, 0.0));
  const ObjectState before = sim.object_states()[0];
  const PrimitiveReport r = sim.press_and_drag({{-0.12, 0.0}, 0.05, 0.0});
  EXPECT_TRUE(r.executed);
  EXPECT_EQ(r.pressed_object, -1);
  EXPECT_NEAR(sim.object_states()[0].pose.x, before.pose.x, 1e-4);
}

TEST(WarningTest, ContactBufferOverflowIsReported) {
  SimConfig config;
  config.physics.nconmax = 4;
  Scene scene;
  for (int i = 0; i < 4; ++i) {
    scene.objects.push_back(make_object(ShapeKind::kDisc, -0.15 + 0.09 * i, 0.0));
  }
  Simulator sim(config, scene);
  const PrimitiveReport r = sim.slide({0, 0.05, 0.0});
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("contact buffer full"), std::string::npos);
}

}  // namespace
}  // namespace flatslide
