// Demonstration-state starts (common/expert/demo_start.h).
#include <gtest/gtest.h>

#include "cluster_fixture.h"
#include "flatslide/demo_start.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

using testing_support::world;

TEST(DemoStartTest, AStartReproducesTheSavedStateExactly) {
  const AppConfig app = world();
  SlideEnv env(EnvConfig{app.sim, app.task, app.reward});
  ScriptedExpert expert;
  int found = 0;
  for (uint64_t seed = 1; seed <= 6 && found < 2; ++seed) {
    const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 4, 2, seed);
    const auto start = demonstration_start(env, expert, scene, seed, 3);
    if (!start) continue;
    ++found;
    EXPECT_GE(start->actions_before_end, 1);
    EXPECT_LE(start->actions_before_end, std::min(3, start->expert_actions - 1));
    env.reset(start->state);
    const SimState now = env.save();
    EXPECT_EQ(now.time, start->state.time);
    EXPECT_EQ(now.qpos, start->state.qpos);  // bit-exact doubles
    EXPECT_EQ(now.qvel, start->state.qvel);
    EXPECT_EQ(now.qacc_warmstart, start->state.qacc_warmstart);
    EXPECT_EQ(env.steps(), 0);
    EXPECT_FALSE(env.done());
  }
  EXPECT_EQ(found, 2) << "the expert should solve most 4-object scenes in >= 2 actions";
}

TEST(DemoStartTest, TheSameDrawGivesTheSameStart) {
  const AppConfig app = world();
  SlideEnv env(EnvConfig{app.sim, app.task, app.reward});
  ScriptedExpert expert;
  const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 4, 2, 3);
  const auto a = demonstration_start(env, expert, scene, 3, 3);
  const auto b = demonstration_start(env, expert, scene, 3, 3);
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_EQ(a->actions_before_end, b->actions_before_end);
    EXPECT_EQ(a->state.qpos, b->state.qpos);
  }
}

}  // namespace
}  // namespace flatslide
