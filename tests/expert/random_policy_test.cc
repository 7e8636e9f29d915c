#include <gtest/gtest.h>

#include <numbers>
#include <set>

#include "flatslide/random_policy.h"
#include "flatslide/rollout.h"
#include "scenes.h"

namespace flatslide {
namespace {

// Three objects; the reach is shrunk so that the one at the far corner is
// out of it (not slidable).
Scene three_objects() {
  Scene s;
  s.objects.push_back(testing::rectangle(/*x=*/0.0, /*y=*/-0.10, 0.05, 0.05, true));
  s.objects.push_back(testing::rectangle(/*x=*/0.10, /*y=*/-0.05, 0.05, 0.05, false));
  s.objects.push_back(testing::rectangle(/*x=*/-0.15, /*y=*/0.12, 0.05, 0.05, false));
  return s;
}

EnvConfig short_reach() {
  EnvConfig c;
  c.sim.workspace.reach_radius = 0.30;  // usable 0.28 m: the corner object is out
  c.sim.primitive.d_min = 0.02;
  c.sim.primitive.d_max = 0.08;
  return c;
}

TEST(RandomPolicy, PicksOnlySlidableObjectsWithinTheBounds) {
  SlideEnv env(short_reach());
  env.reset(three_objects());
  const std::vector<bool> slidable = env.slidable();
  ASSERT_TRUE(slidable[0] && slidable[1]);
  ASSERT_FALSE(slidable[2]);
  RandomPolicy policy(/*seed=*/3);
  policy.begin_episode(env, /*episode_seed=*/3);
  std::set<int> picked;
  for (int i = 0; i < 500; ++i) {
    const SlideAction a = policy.act(env);
    ASSERT_TRUE(slidable.at(a.object)) << "object " << a.object;
    EXPECT_GE(a.distance, 0.02);
    EXPECT_LE(a.distance, 0.08);
    EXPECT_GE(a.angle, -std::numbers::pi);
    EXPECT_LT(a.angle, std::numbers::pi);
    picked.insert(a.object);
  }
  EXPECT_EQ(picked.size(), 2u) << "both slidable objects get picked";
}

TEST(RandomPolicy, GivesTheSameActionsForTheSameEpisodeSeed) {
  SlideEnv env(EnvConfig{});
  env.reset(three_objects());
  RandomPolicy a(/*seed=*/1), b(/*seed=*/99);
  a.begin_episode(env, /*episode_seed=*/42);
  b.begin_episode(env, /*episode_seed=*/42);
  for (int i = 0; i < 20; ++i) {
    const SlideAction x = a.act(env), y = b.act(env);
    EXPECT_EQ(x.object, y.object);
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.angle, y.angle);
  }
  RandomPolicy c(/*seed=*/1);
  c.begin_episode(env, /*episode_seed=*/43);
  a.begin_episode(env, /*episode_seed=*/42);
  EXPECT_NE(a.act(env).angle, c.act(env).angle) << "another seed, other actions";
}

TEST(RandomPolicy, RunsWholeEpisodesToAnEnd) {
  EnvConfig config;
  config.task.max_steps = 3;
  SlideEnv env(config);
  RandomPolicy policy;
  const EpisodeSummary e = run_episode(env, policy, three_objects(), /*episode_seed=*/5);
  EXPECT_NE(e.end, EpisodeEnd::kNone);
  EXPECT_LE(e.actions, 3);
  EXPECT_EQ(static_cast<int>(e.taken.size()), e.actions);
}

}  // namespace
}  // namespace flatslide
