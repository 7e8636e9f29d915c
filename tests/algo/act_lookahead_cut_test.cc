// The look-ahead's cut (PerObjectTd3Config::lookahead_cut): rollouts that
// can no longer change the pick stop early, and the choice stays the one
// made with every rollout run to its end.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lookahead_rig.h"

namespace flatslide {
namespace {

using testing::Rig;

ActionChoice choose_tallied(PerObjectTd3Agent& agent, ObservationBuilder& obs,
                            const SlideEnv& env, LookaheadTally& tally) {
  std::mt19937_64 rng(3);
  std::vector<float> columns;
  return choose_action(agent, obs, env, Exploration{}, rng, columns, &tally);
}

// In estimated actions with the slack, the expert's act and two bases
// refined for up to three rounds (every rule the cut must respect), over the
// first steps of four episodes: the same choice with and without the cut,
// and with it some rollouts cut and fewer twin slides.
TEST(ActLookaheadTest, CuttingHopelessRolloutsChangesNoChoice) {
  Rig rig;
  PerObjectTd3Config c = rig.config(3, true, 1, 3, true);
  c.lookahead_actions_slack = 0.25;
  c.lookahead_expert = true;
  c.lookahead_refine_d = {0.15};
  c.lookahead_refine_rounds = 3;
  c.lookahead_refine_top = 2;
  PerObjectTd3Config whole = c;
  whole.lookahead_cut = false;
  PerObjectTd3Agent cutting = rig.agent(c);
  PerObjectTd3Agent uncut = rig.agent(whole);
  LookaheadTally with, without;
  SlideEnv env(rig.env_config);
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    env.reset(rig.scene(seed));
    for (int step = 0; step < 3; ++step) {
      const ActionChoice got = choose_tallied(cutting, rig.obs, env, with);
      const ActionChoice want = choose_tallied(uncut, rig.obs, env, without);
      ASSERT_EQ(got.object, want.object) << "scene " << seed << " step " << step;
      ASSERT_EQ(got.a_d, want.a_d) << "scene " << seed << " step " << step;
      ASSERT_EQ(got.a_theta, want.a_theta) << "scene " << seed << " step " << step;
      if (got.object < 0 || env.step(cutting.to_slide(got)).done()) break;
    }
  }
  EXPECT_EQ(without.cut, 0);
  EXPECT_GT(with.cut, 0) << "no rollout was ever cut";
  EXPECT_LT(with.slides, without.slides);
}

}  // namespace
}  // namespace flatslide
