// plan_drag (flatslide/slide_plan.h): hand-computed plans, and the
// simulator executing exactly the plan that poses and shapes predict.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flatslide/simulator.h"
#include "flatslide/slide_plan.h"
#include "sim_fixtures.h"

namespace flatslide {
namespace {

using testing::make_object;

std::vector<ObjectState> states_of(const Scene& s) {
  std::vector<ObjectState> states(s.objects.size());
  for (size_t i = 0; i < states.size(); ++i) states[i].pose = s.objects[i].pose;
  return states;
}

// A 5 cm square target at x = 6 cm and a 5 cm square obstacle at 12.5 cm,
// both on y = 0 of the default 40 x 32 cm table.
Scene target_and_obstacle() {
  Scene s;
  s.objects.push_back(make_object(ShapeKind::kRectangle, 0.06, 0.0, 0, true, 0.05, 0.05));
  s.objects.push_back(make_object(ShapeKind::kRectangle, 0.125, 0.0, 0, false, 0.05, 0.05));
  return s;
}

TEST(SlidePlanTest, TheShoveGuardStopsTheDragWhereTheObstacleReachesTheMargin) {
  const Scene s = target_and_obstacle();
  const SimConfig c;
  const SlidePlan p = plan_drag(s, states_of(s), c.workspace, c.primitive, 0, {0.06, 0.0}, 0.15, 0);
  ASSERT_TRUE(p.ok);
  // Faces 1.5 cm apart, contact 2 mm early (the model's slack): 1.3 cm; then
  // the obstacle's centroid may travel 20 - 0.6 - 12.5 = 6.9 cm.
  EXPECT_NEAR(p.distance, 0.013 + 0.069, 1e-9);
  EXPECT_TRUE(p.clipped && p.table_clipped && p.shove_clipped);
  EXPECT_NEAR(p.end.x, 0.06 + 0.082, 1e-9);
}

TEST(SlidePlanTest, AFallenObstacleIsIgnoredAndTheTableGuardAloneDecides) {
  const Scene s = target_and_obstacle();
  std::vector<ObjectState> states = states_of(s);
  states[1].fell = true;
  const SimConfig c;
  const SlidePlan p = plan_drag(s, states, c.workspace, c.primitive, 0, {0.06, 0.0}, 0.15, 0);
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(p.distance, 0.20 - 0.006 - 0.06, 1e-9);
  EXPECT_TRUE(p.table_clipped);
  EXPECT_FALSE(p.shove_clipped);
}

TEST(SlidePlanTest, ThePlanReadsTheStatesNotTheScenePoses) {
  const Scene s = target_and_obstacle();
  std::vector<ObjectState> states = states_of(s);
  states[1].pose.y = 0.10;  // moved out of the path
  const SimConfig c;
  const SlidePlan p = plan_drag(s, states, c.workspace, c.primitive, 0, {0.06, 0.0}, 0.05, 0);
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(p.distance, 0.05, 1e-12);
  EXPECT_FALSE(p.clipped);
}

TEST(SlidePlanTest, AStartOutOfReachIsNotOk) {
  const Scene s = target_and_obstacle();
  SimConfig c;
  c.workspace.robot_base = {0.0, -0.7};
  const SlidePlan p = plan_drag(s, states_of(s), c.workspace, c.primitive, 0, {0.06, 0.0}, 0.1, 0);
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.rejected_reason.find("beyond the usable reach"), std::string::npos);
}

// What a policy predicts at act time is what the simulator then executes.
TEST(SlidePlanTest, TheSimulatorExecutesThePlannedDrag) {
  const Scene s = testing::three_object_scene();
  const SimConfig c;
  for (int k = 0; k < 3; ++k) {
    for (double angle : {0.0, 2.0, -2.5}) {
      Simulator sim(c, s);
      const std::vector<ObjectState> states = sim.object_states();
      const Pose2 p0 = states[k].pose;
      const SlidePlan plan = plan_drag(s, states, c.workspace, c.primitive, k, {p0.x, p0.y},
                                       0.12, angle);
      const PrimitiveReport r = sim.slide({k, 0.12, angle});
      ASSERT_EQ(plan.ok, r.executed) << "object " << k << " angle " << angle;
      EXPECT_DOUBLE_EQ(plan.distance, r.executed_distance) << "object " << k << " angle " << angle;
      EXPECT_EQ(plan.shove_clipped, r.shove_clipped);
    }
  }
}

}  // namespace
}  // namespace flatslide
