#include <gtest/gtest.h>

#include <stdexcept>

#include "flatslide/expert.h"
#include "flatslide/rollout.h"
#include "flatslide/scenegen.h"
#include "scenes.h"

namespace flatslide {
namespace {

EnvConfig default_env() { return EnvConfig{}; }

TEST(ScriptedExpert, SolvesATargetNearAnEdgeInOneOrTwoActions) {
  SlideEnv env(default_env());
  ScriptedExpert expert;
  const EpisodeSummary e =
      run_episode(env, expert, testing::target_near_edge(), /*episode_seed=*/1);
  EXPECT_EQ(e.end, EpisodeEnd::kSuccess) << episode_end_name(e.end);
  EXPECT_LE(e.actions, 2);
  EXPECT_EQ(e.taken.front().object, 0) << "the target itself needs only to slide";
}

TEST(ScriptedExpert, ClearsABlockedCorridorAndSucceedsWithinTheStepLimit) {
  const Scene scene = testing::target_boxed_in();
  ASSERT_TRUE(is_challenging(scene)) << "the scene must block every straight slide";
  SlideEnv env(default_env());
  ScriptedExpert expert;
  const EpisodeSummary e = run_episode(env, expert, scene, /*episode_seed=*/1);
  EXPECT_EQ(e.end, EpisodeEnd::kSuccess) << episode_end_name(e.end);
  EXPECT_LE(e.actions, env.config().task.max_steps);
  EXPECT_FALSE(env.status().any_fell);
}

TEST(ScriptedExpert, GivesTheSameActionsForTheSameSeedAndScene) {
  const Scene scene = testing::target_boxed_in();
  SlideEnv env_a(default_env()), env_b(default_env());
  ScriptedExpert a, b;
  const EpisodeSummary ea = run_episode(env_a, a, scene, /*episode_seed=*/7);
  const EpisodeSummary eb = run_episode(env_b, b, scene, /*episode_seed=*/7);
  ASSERT_EQ(ea.taken.size(), eb.taken.size());
  for (size_t i = 0; i < ea.taken.size(); ++i) {
    EXPECT_EQ(ea.taken[i].object, eb.taken[i].object) << "action " << i;
    EXPECT_EQ(ea.taken[i].distance, eb.taken[i].distance) << "action " << i;
    EXPECT_EQ(ea.taken[i].angle, eb.taken[i].angle) << "action " << i;
  }
}

TEST(ScriptedExpert, SimulatesABoundedNumberOfPrimitivesPerAction) {
  ExpertConfig config;
  config.max_candidates = 3;
  SlideEnv env(default_env());
  env.reset(testing::target_boxed_in());
  ScriptedExpert expert(config);
  expert.begin_episode(env, /*episode_seed=*/1);
  expert.act(env);
  EXPECT_GE(expert.simulated(), 1);
  // Two stages (proposals, fallback) of max_candidates, each with one retry.
  EXPECT_LE(expert.simulated(), 4 * config.max_candidates);
}

TEST(ScriptedExpert, RejectsAConfigWithoutCandidates) {
  ExpertConfig config;
  config.max_candidates = 0;
  EXPECT_THROW(ScriptedExpert{config}, std::invalid_argument);
  EXPECT_NE(validate_expert_config(config), "");
  EXPECT_EQ(validate_expert_config(ExpertConfig{}), "");
}

// The look-ahead's cut reads the cost-to-go as never negative.
TEST(ScriptedExpert, RejectsANegativeCost) {
  ExpertConfig config;
  config.blocker_cost = -0.5;
  EXPECT_THROW(ScriptedExpert{config}, std::invalid_argument);
  EXPECT_NE(validate_expert_config(config).find("blocker_cost"), std::string::npos);
}

TEST(RunEpisode, TakesNoActionOnASceneThatStartsSolved) {
  Scene scene;
  // 6 cm square with 1.5 cm (a quarter of it) past x_max: graspable at once.
  scene.objects.push_back(testing::rectangle(/*x=*/0.185, /*y=*/0.0, 0.06, 0.06, true));
  SlideEnv env(default_env());
  ScriptedExpert expert;
  const EpisodeSummary e = run_episode(env, expert, scene, /*episode_seed=*/1);
  EXPECT_EQ(e.end, EpisodeEnd::kSuccess);
  EXPECT_EQ(e.actions, 0);
  EXPECT_TRUE(e.taken.empty());
}

}  // namespace
}  // namespace flatslide
