#include <gtest/gtest.h>

#include <numbers>

#include "flatslide/env.h"

namespace flatslide {
namespace {

constexpr double kPi = std::numbers::pi;

ObjectSpec square(double x, double y, bool target) {
  ObjectSpec o;
  o.shape = {ShapeKind::kRectangle, 0.06, 0.06, 0.015};
  o.pose = {x, y, 0};
  o.target = target;
  return o;
}

// One target 6 cm wide whose centroid is 5 cm inside the x_max edge.
Scene target_near_x_max() {
  Scene s;
  s.objects.push_back(square(TableSpec{}.size_x / 2 - 0.05, 0.0, true));
  return s;
}

TEST(SlideEnvTest, SlidingTheTargetOverTheEdgeSucceedsWithZeroReward) {
  SlideEnv env(EnvConfig{});
  env.reset(target_near_x_max());
  ASSERT_FALSE(env.done());
  // 3.5 cm along +x: the centroid ends 1.5 cm inside, 0.5 / 6 ... about 33%
  // of the area past the edge.
  const StepResult r = env.step(SlideAction{0, 0.035, 0.0});
  EXPECT_EQ(r.end, EpisodeEnd::kSuccess);
  EXPECT_TRUE(r.status.objects[0].graspable);
  EXPECT_EQ(r.reward.sparse, 0.0);
  EXPECT_EQ(env.steps(), 1);
}

TEST(SlideEnvTest, PushingAnObjectOffTheTableEndsTheEpisodeAsFell) {
  EnvConfig config;
  config.sim.primitive.keep_on_table = false;
  SlideEnv env(config);
  env.reset(target_near_x_max());
  const StepResult r = env.step(SlideAction{0, 0.12, 0.0});
  EXPECT_EQ(r.end, EpisodeEnd::kFell);
  EXPECT_TRUE(r.states[0].fell);
  EXPECT_EQ(r.reward.sparse, -1.0);
}

// With the table guard (the default) the same 12 cm push stops the pad 6 mm
// inside the edge: the target stays, overhangs by about 40% and is graspable.
TEST(SlideEnvTest, TheTableGuardTurnsTheSamePushIntoASuccess) {
  SlideEnv env(EnvConfig{});
  env.reset(target_near_x_max());
  const StepResult r = env.step(SlideAction{0, 0.12, 0.0});
  EXPECT_TRUE(r.primitive.table_clipped);
  EXPECT_FALSE(r.states[0].fell);
  EXPECT_EQ(r.end, EpisodeEnd::kSuccess);
}

TEST(SlideEnvTest, EpisodeEndsAtTheStepLimitAndRefusesMoreSteps) {
  EnvConfig config;
  config.task.max_steps = 2;
  SlideEnv env(config);
  env.reset(target_near_x_max());
  EXPECT_EQ(env.step(SlideAction{0, 0.01, kPi}).end, EpisodeEnd::kNone);
  EXPECT_EQ(env.step(SlideAction{0, 0.01, kPi}).end, EpisodeEnd::kStepLimit);
  EXPECT_THROW(env.step(SlideAction{0, 0.01, kPi}), std::logic_error);
}

TEST(SlideEnvTest, RejectedPrimitiveCountsAsAStepAndPaysTheSparseReward) {
  SlideEnv env(EnvConfig{});
  env.reset(target_near_x_max());
  const StepResult r = env.step(SlideAction{5, 0.05, 0.0});  // no object 5
  EXPECT_FALSE(r.primitive.executed);
  EXPECT_EQ(env.steps(), 1);
  EXPECT_EQ(r.reward.total, -1.0);
}

TEST(SlideEnvTest, ResetFromASavedStateContinuesIdentically) {
  Scene scene = target_near_x_max();
  scene.objects.push_back(square(-0.05, 0.0, false));
  SlideEnv a(EnvConfig{});
  a.reset(scene);
  a.step(SlideAction{1, 0.05, kPi / 2});
  const SimState mid = a.save();
  const StepResult ra = a.step(SlideAction{0, 0.02, kPi});
  SlideEnv b(EnvConfig{});
  b.reset(mid);
  EXPECT_EQ(b.steps(), 0);
  const StepResult rb = b.step(SlideAction{0, 0.02, kPi});
  EXPECT_EQ(ra.states[0].pose.x, rb.states[0].pose.x);
  EXPECT_EQ(ra.states[1].pose.y, rb.states[1].pose.y);
}

TEST(SlideEnvTest, ObjectsOutOfReachAreNotSlidable) {
  EnvConfig config;
  config.sim.workspace.robot_base = {0.25, -0.40};
  SlideEnv env(config);
  Scene scene;
  scene.objects.push_back(square(0.10, -0.10, true));  // 0.33 m from the base
  scene.objects.push_back(square(-0.15, 0.12, false)); // 0.64 m from the base
  env.reset(scene);
  EXPECT_EQ(env.slidable(), (std::vector<bool>{true, false}));
}

TEST(SlideEnvTest, ASceneThatStartsSolvedEndsBeforeAnyAction) {
  SlideEnv env(EnvConfig{});
  Scene s;
  s.objects.push_back(square(TableSpec{}.size_x / 2 - 0.015, 0.0, true));
  env.reset(s);
  EXPECT_EQ(env.end(), EpisodeEnd::kSuccess);
}

}  // namespace
}  // namespace flatslide
