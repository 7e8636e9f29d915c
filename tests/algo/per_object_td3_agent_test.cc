#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "flatslide/masks.h"
#include "flatslide/per_object_td3_agent.h"

namespace flatslide {
namespace {

constexpr int kDim = kObjectFeatureSize + 4;

// A synthetic batch: states of 1-3 objects with random features (all
// slidable: fell flag 0, reach ratio 0.5).
AgentBatch synthetic_batch(int size, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return float((rng() >> 11) * 0x1.0p-53) * 2 - 1; };
  AgentBatch b;
  b.offsets = {0};
  b.offsets_next = {0};
  std::vector<float> cols, next;
  for (int s = 0; s < size; ++s) {
    const int n = 1 + s % 3;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < kDim; ++i) {
        const bool flag_slot = i == kFeatFell || i == kFeatReachRatio;
        cols.push_back(flag_slot ? (i == kFeatFell ? 0.f : 0.5f) : u());
        next.push_back(flag_slot ? (i == kFeatFell ? 0.f : 0.5f) : u());
      }
    }
    b.offsets.push_back(b.offsets.back() + n);
    b.offsets_next.push_back(b.offsets_next.back() + n);
    b.executed.push_back(b.offsets[s] + int(rng() % n));
    b.reward.push_back(s % 4 == 0 ? 0.f : -1.f);
    b.discount.push_back(s % 4 == 0 ? 0.f : 0.95f);
  }
  b.x = Eigen::Map<nn::Mat<float>>(cols.data(), kDim, b.offsets.back());
  b.x_next = Eigen::Map<nn::Mat<float>>(next.data(), kDim, b.offsets_next.back());
  b.action = nn::Mat<float>::Random(2, size);
  return b;
}

TEST(PerObjectTd3AgentTest, SameSeedGivesBitIdenticalWeightsAfterUpdates) {
  const AgentBatch batch = synthetic_batch(32, 5);
  auto run = [&] {
    PerObjectTd3Agent agent(kDim, PerObjectTd3Config{}, PrimitiveConfig{});
    std::mt19937_64 rng(9);
    for (int i = 0; i < 6; ++i) agent.update(batch, rng);
    std::vector<float> w;
    for (const auto& p : agent.actor().params()) w.insert(w.end(), p.data, p.data + p.size);
    for (const auto& p : agent.critic(1).params()) w.insert(w.end(), p.data, p.data + p.size);
    return w;
  };
  EXPECT_EQ(run(), run());
}

TEST(PerObjectTd3AgentTest, CriticFitsTerminalRewards) {
  // All transitions terminal: the critic's target is the reward itself.
  AgentBatch batch = synthetic_batch(64, 7);
  for (float& d : batch.discount) d = 0;
  for (bool displacement : {false, true}) {
    PerObjectTd3Config config;
    config.critic_displacement = displacement;
    PerObjectTd3Agent agent(kDim, config, PrimitiveConfig{});
    std::mt19937_64 rng(1);
    const double first = agent.update(batch, rng).critic_loss;
    double last = first;
    for (int i = 0; i < 300; ++i) last = agent.update(batch, rng).critic_loss;
    EXPECT_LT(last, 0.1 * first) << (displacement ? "with" : "without") << " displacement";
  }
}

TEST(PerObjectTd3AgentTest, ActionsMapToTheConfiguredBoundsAndBack) {
  PerObjectTd3Agent agent(kDim, PerObjectTd3Config{}, PrimitiveConfig{0.01, 0.15});
  ActionChoice c;
  c.object = 2;
  c.a_d = 1.0f;
  c.a_theta = -0.5f;
  const SlideAction a = agent.to_slide(c);
  EXPECT_NEAR(a.distance, 0.15, 1e-7);
  EXPECT_NEAR(a.angle, -std::numbers::pi / 2, 1e-6);
  float a_d, a_theta;
  agent.encode(0.08, 3.0 * std::numbers::pi / 2, a_d, a_theta);
  EXPECT_NEAR(a_d, 0.0, 1e-6);
  EXPECT_NEAR(a_theta, -0.5, 1e-6);  // 3 pi / 2 wraps to -pi / 2
}

TEST(PerObjectTd3AgentTest, ActPicksOnlySlidableObjects) {
  PerObjectTd3Agent agent(kDim, PerObjectTd3Config{}, PrimitiveConfig{});
  std::vector<float> x(3 * kDim, 0.1f);
  for (int j = 0; j < 3; ++j) x[j * kDim + kFeatReachRatio] = 0.5f;
  x[0 * kDim + kFeatFell] = 1.0f;   // fallen
  x[2 * kDim + kFeatReachRatio] = 1.2f;  // out of reach
  std::mt19937_64 rng(3);
  for (double eps : {0.0, 1.0}) {
    const ActionChoice c = agent.act(x.data(), 3, {eps, 0.3}, rng);
    EXPECT_EQ(c.object, 1);
    EXPECT_TRUE(std::isnan(c.q[0]));
    EXPECT_GE(c.a_d, -1.0f);
    EXPECT_LE(c.a_d, 1.0f);
  }
}

// The veto leaves its objects out of the greedy choice and of epsilon's
// draws, sees each object's own proposal, and leaves the choice over all
// slidable objects when it vetoes every one.
TEST(PerObjectTd3AgentTest, ActLeavesOutVetoedObjectsUnlessAllAreVetoed) {
  PerObjectTd3Agent agent(kDim, PerObjectTd3Config{}, PrimitiveConfig{});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  const int n = 4;
  std::vector<float> x(n * kDim);
  for (float& v : x) v = u(rng);
  for (int j = 0; j < n; ++j) x[j * kDim + kFeatFell] = 0, x[j * kDim + kFeatReachRatio] = 0.5f;
  const ActionChoice free = agent.act(x.data(), n, {}, rng);
  ASSERT_GE(free.object, 0);
  std::vector<std::pair<float, float>> seen(n);
  const ActVeto best_out = [&](int k, float a_d, float a_theta) {
    seen[k] = {a_d, a_theta};
    return k == free.object;
  };
  const ActionChoice c = agent.act(x.data(), n, {}, rng, best_out);
  EXPECT_NE(c.object, free.object);
  EXPECT_TRUE(std::isnan(c.q[free.object]));
  EXPECT_EQ(seen[free.object].first, free.a_d);  // the veto judged the proposal itself
  EXPECT_EQ(seen[free.object].second, free.a_theta);
  for (int trial = 0; trial < 20; ++trial) {
    EXPECT_NE(agent.act(x.data(), n, {1.0, 0.0}, rng, best_out).object, free.object);
  }
  const ActionChoice all = agent.act(x.data(), n, {}, rng, [](int, float, float) { return true; });
  EXPECT_EQ(all.object, free.object);
}

// min(Q1, Q2) of one object's action, one critic query at a time.
float twin_min(PerObjectTd3Agent& agent, const std::vector<float>& x, int n, int k, float a_d,
               float a_theta) {
  const Eigen::Map<const nn::Mat<float>> xs(x.data(), kDim, n);
  nn::Mat<float> extra(3, 1);
  extra << a_d, std::cos(std::numbers::pi_v<float> * a_theta),
      std::sin(std::numbers::pi_v<float> * a_theta);
  const float q1 = agent.critic(0).forward(xs, {0, n}, {k}, extra)(0, 0);
  const float q2 = agent.critic(1).forward(xs, {0, n}, {k}, extra)(0, 0);
  return std::min(q1, q2);
}

// The act-time search against a brute force over the same grid: the chosen
// object and action are the best candidate by min(Q1, Q2) over every
// object's grid around its proposal, with a_d clamped and a_theta wrapped
// (offsets this large reach both), and never worse than the proposal itself.
TEST(PerObjectTd3AgentTest, ActTimeSearchPicksTheBestCandidateOfTheGrid) {
  PerObjectTd3Config config;
  config.search_d = {0.5, 1.5};
  config.search_theta = {0.9};
  PerObjectTd3Agent agent(kDim, config, PrimitiveConfig{});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  const int n = 4;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<float> x(n * kDim);
    for (float& v : x) v = u(rng);
    for (int j = 0; j < n; ++j) x[j * kDim + kFeatFell] = 0, x[j * kDim + kFeatReachRatio] = 0.5f;
    const ActionChoice c = agent.act(x.data(), n, {}, rng);
    const Eigen::Map<const nn::Mat<float>> xs(x.data(), kDim, n);
    const nn::Mat<float> a =
        agent.actor().forward(xs, {0, n}, {0, 1, 2, 3}, nn::Mat<float>(0, n)).array().tanh();
    int best_k = -1;
    float best = 0, best_d = 0, best_t = 0;
    for (int k = 0; k < n; ++k) {
      const float own = twin_min(agent, x, n, k, a(0, k), a(1, k));
      float top = own;
      for (float dd : {0.f, 0.5f, -0.5f, 1.5f, -1.5f}) {
        for (float dt : {0.f, 0.9f, -0.9f}) {
          const float cd = std::clamp(a(0, k) + dd, -1.f, 1.f);
          float ct = a(1, k) + dt;
          ct -= 2.f * std::floor((ct + 1.f) / 2.f);
          const float v = twin_min(agent, x, n, k, cd, ct);
          top = std::max(top, v);
          if (best_k < 0 || v > best) best_k = k, best = v, best_d = cd, best_t = ct;
        }
      }
      EXPECT_NEAR(c.q[k], top, 1e-5) << "object " << k;
      EXPECT_GE(c.q[k], own - 1e-6f);
    }
    EXPECT_EQ(c.object, best_k);
    EXPECT_NEAR(c.a_d, best_d, 1e-6);
    EXPECT_NEAR(c.a_theta, best_t, 1e-6);
  }
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {

// A contextual bandit through the whole actor-critic pipeline: one object
// per state, feature 0 is a number c in [-0.8, 0.8], the reward of action
// (a_d, a_theta) is -|a_d - c| - |a_theta - c / 2| and every step ends the
// episode. The greedy actor must learn a_d = c and a_theta = c / 2.
TEST(PerObjectTd3AgentTest, ActorLearnsABanditWhoseBestActionFollowsAFeature) {
  std::mt19937_64 rng(11);
  auto u = [&] { return float((rng() >> 11) * 0x1.0p-53) * 2 - 1; };
  auto column = [&](float c, float* col) {
    for (int i = 0; i < kDim; ++i) col[i] = 0;
    col[0] = c;
    col[kFeatReachRatio] = 0.5f;
  };
  PerObjectTd3Config config;
  config.actor_lr = 1e-3;
  config.critic_lr = 1e-3;
  PerObjectTd3Agent agent(kDim, config, PrimitiveConfig{});
  const int b = 64;
  AgentBatch batch;
  batch.offsets.resize(b + 1);
  batch.offsets_next.resize(b + 1);
  batch.executed.resize(b);
  batch.reward.resize(b);
  batch.discount.assign(b, 0.0f);
  batch.action.resize(2, b);
  batch.x.resize(kDim, b);
  batch.x_next.resize(kDim, b);
  for (int step = 0; step < 1500; ++step) {
    for (int i = 0; i < b; ++i) {
      const float c = 0.8f * u();
      column(c, batch.x.col(i).data());
      column(c, batch.x_next.col(i).data());
      batch.offsets[i + 1] = batch.offsets_next[i + 1] = i + 1;
      batch.executed[i] = i;
      batch.action(0, i) = u();
      batch.action(1, i) = u();
      batch.reward[i] =
          -std::abs(batch.action(0, i) - c) - std::abs(batch.action(1, i) - c / 2);
    }
    agent.update(batch, rng);
  }
  double error = 0;
  for (float c : {-0.6f, -0.2f, 0.3f, 0.7f}) {
    std::vector<float> col(kDim);
    column(c, col.data());
    const ActionChoice a = agent.act(col.data(), 1, {}, rng);
    error += std::abs(a.a_d - c) + std::abs(a.a_theta - c / 2);
  }
  EXPECT_LT(error / 4, 0.15);
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {

std::vector<float> all_weights(PerObjectTd3Agent& a) {
  std::vector<float> w;
  for (SetNet* n : {&a.actor(), &a.critic(0), &a.critic(1)}) {
    for (const auto& p : n->params()) w.insert(w.end(), p.data, p.data + p.size);
  }
  return w;
}

TEST(PerObjectTd3AgentTest, CheckpointRoundTripContinuesTrainingIdentically) {
  const AgentBatch batch = synthetic_batch(16, 3);
  const std::filesystem::path dir = ::testing::TempDir() + "/flatslide_agent_ckpt";
  std::filesystem::remove_all(dir);
  PerObjectTd3Agent original(kDim, PerObjectTd3Config{}, PrimitiveConfig{});
  std::mt19937_64 rng(4);
  for (int i = 0; i < 5; ++i) original.update(batch, rng);
  original.save(dir);
  PerObjectTd3Agent restored(kDim, [] { PerObjectTd3Config c; c.seed = 99; return c; }(), PrimitiveConfig{});
  restored.load(dir);
  EXPECT_EQ(restored.updates(), 5);
  EXPECT_EQ(all_weights(restored), all_weights(original));
  std::mt19937_64 rng_a(8), rng_b(8);
  for (int i = 0; i < 3; ++i) {
    original.update(batch, rng_a);
    restored.update(batch, rng_b);
  }
  EXPECT_EQ(all_weights(restored), all_weights(original));
}

TEST(PerObjectTd3AgentTest, CheckpointOfAnotherArchitectureIsRefused) {
  const std::filesystem::path dir = ::testing::TempDir() + "/flatslide_agent_ckpt_arch";
  std::filesystem::remove_all(dir);
  PerObjectTd3Agent small(kDim, PerObjectTd3Config{}, PrimitiveConfig{});
  small.save(dir);
  PerObjectTd3Config wide;
  wide.critic.encoder = {64, 64};
  PerObjectTd3Agent other(kDim, wide, PrimitiveConfig{});
  EXPECT_THROW(other.load(dir), std::runtime_error);
  PerObjectTd3Config displaced;  // critics with 9 action rows instead of 3
  displaced.critic_displacement = true;
  PerObjectTd3Agent third(kDim, displaced, PrimitiveConfig{});
  EXPECT_THROW(third.load(dir), std::runtime_error);
}

}  // namespace
}  // namespace flatslide
