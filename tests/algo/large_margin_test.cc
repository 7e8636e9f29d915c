// The large-margin loss on the choice of object (flatslide/large_margin.h)
// and what it teaches PerObjectTd3Agent's critic.
#include "flatslide/large_margin.h"

#include <gtest/gtest.h>

#include <random>

#include "flatslide/masks.h"
#include "flatslide/per_object_td3_agent.h"

namespace flatslide {
namespace {

TEST(LargeMarginTest, HandComputedHingeAndGradient) {
  // Row 0: expert 1.0, others 0.8 and 0.2: hinge 0.8 + 0.5 - 1.0 = 0.3.
  // Row 1: expert 2.0, other 0.0: 0.5 - 2.0 < 0, inactive.
  // Row 2: no other object: 0.
  const std::vector<float> q = {1.0f, 2.0f, 5.0f, 0.8f, 0.2f, 0.0f};
  const std::vector<MarginRow> rows = {{0, 3, 2}, {1, 5, 1}, {2, 6, 0}};
  const MarginResult r = large_margin(q.data(), 6, rows, 0.5, 3.0);
  EXPECT_EQ(r.active, 1);
  EXPECT_NEAR(r.loss, 3.0 / 3 * 0.3, 1e-6);
  const std::vector<float> g = {-1.0f, 0, 0, 1.0f, 0, 0};  // weight / rows = 1
  for (size_t i = 0; i < g.size(); ++i) EXPECT_FLOAT_EQ(r.grad[i], g[i]) << i;
}

TEST(LargeMarginTest, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  std::normal_distribution<float> n(0, 1);
  std::vector<float> q(12);
  for (float& v : q) v = n(rng);
  const std::vector<MarginRow> rows = {{0, 4, 3}, {1, 7, 2}, {2, 9, 3}, {3, 12, 0}};
  const MarginResult r = large_margin(q.data(), 12, rows, 0.7, 1.5);
  for (int i = 0; i < 12; ++i) {
    std::vector<float> up = q, down = q;
    up[i] += 1e-3f;
    down[i] -= 1e-3f;
    const double fd = (large_margin(up.data(), 12, rows, 0.7, 1.5).loss -
                       large_margin(down.data(), 12, rows, 0.7, 1.5).loss) / 2e-3;
    EXPECT_NEAR(r.grad[i], fd, 1e-3) << "entry " << i;
  }
}

TEST(LargeMarginTest, ARowOutsideQIsAnError) {
  const std::vector<float> q = {0, 0};
  EXPECT_THROW(large_margin(q.data(), 2, {{0, 1, 2}}, 0.5, 1), std::invalid_argument);
}

constexpr int kDim = kObjectFeatureSize + 4;

// Demonstration states of three objects whose feature 0 is random; the
// expert always slides the object with the largest feature 0, with the same
// action, and every step ends the episode with the same reward, so the TD
// loss says nothing about which object is better. With the margin loss the
// greedy choice must learn the expert's object; without it, it should not.
AgentBatch expert_choice_batch(std::mt19937_64& rng, int states) {
  std::uniform_real_distribution<float> u(-1, 1);
  AgentBatch b;
  b.offsets = {0};
  b.x.setZero(kDim, 3 * states);
  for (int s = 0; s < states; ++s) {
    int best = 0;
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * s + j;
      b.x(0, c) = u(rng);
      b.x(kFeatReachRatio, c) = 0.5f;
      if (b.x(0, c) > b.x(0, 3 * s + best)) best = j;
    }
    b.offsets.push_back(3 * (s + 1));
    b.executed.push_back(3 * s + best);
    b.reward.push_back(-1.0f);
    b.discount.push_back(0.0f);
  }
  b.x_next = b.x;
  b.offsets_next = b.offsets;
  b.action.setConstant(2, states, 0.2f);
  b.demo_rows = states;
  return b;
}

// Share of fresh states where the greedy choice is the expert's.
double agreement(PerObjectTd3Agent& agent, std::mt19937_64& rng) {
  int agree = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const AgentBatch s = expert_choice_batch(rng, 1);
    const ActionChoice c = agent.act(s.x.data(), 3, {}, rng);
    agree += c.object == s.executed[0];
  }
  return double(agree) / trials;
}

TEST(LargeMarginTest, TheCriticLearnsTheExpertsChoiceOfObject) {
  double share[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    PerObjectTd3Config config;
    config.margin_weight = on ? 1.0 : 0.0;
    config.critic_lr = 1e-3;
    PerObjectTd3Agent agent(kDim, config, PrimitiveConfig{});
    std::mt19937_64 rng(21);
    for (int step = 0; step < 400; ++step) agent.update(expert_choice_batch(rng, 32), rng);
    share[on] = agreement(agent, rng);
  }
  EXPECT_GT(share[1], 0.9) << "with the margin";
  EXPECT_LT(share[0], 0.7) << "without it";
}

}  // namespace
}  // namespace flatslide
