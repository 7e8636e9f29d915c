// Statistical tests of sampling: uniform selection and the train/demo mix.
// Fixed seeds, so they cannot flake; the bounds would also hold for almost
// every other seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flatslide/mixed_sampler.h"
#include "flatslide/replay_buffer.h"
#include "replay_test_util.h"

namespace flatslide {
namespace {

using testing::make_transition;

BufferOptions free_options(std::size_t capacity, uint64_t seed) {
  BufferOptions o;
  o.capacity_transitions = capacity;
  o.limiter.samples_per_insert = 0;
  o.limiter.min_size_to_sample = 1;
  o.seed = seed;
  return o;
}

// Pearson's statistic of `counts` against equal expectation.
double chi_square(const std::vector<int>& counts, double draws) {
  const double expected = draws / static_cast<double>(counts.size());
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

TEST(UniformSamplingTest, EveryStoredItemIsEquallyLikely) {
  // 60 inserts into 50 slots: ids 10..59 stay, 0..9 were evicted.
  ReplayBuffer buffer(free_options(/*capacity=*/50, /*seed=*/12345));
  for (uint64_t id = 0; id < 60; ++id) buffer.insert(make_transition(id));
  std::vector<int> counts(50, 0);
  std::vector<Transition> batch;
  const int batches = 400, batch_size = 500;
  for (int b = 0; b < batches; ++b) {
    buffer.sample(batch_size, batch);
    for (const Transition& t : batch) {
      ASSERT_GE(t.episode_id, 10u) << "an evicted item was sampled";
      ++counts[t.episode_id - 10];
    }
  }
  // 49 degrees of freedom: mean 49, sd sqrt(98) = 9.9. The bound is mean +
  // 8 sd (p < 1e-9); a selector that never picks one item scores ~4000.
  const double chi2 = chi_square(counts, batches * batch_size);
  EXPECT_LT(chi2, 49 + 8 * std::sqrt(98.0));
  EXPECT_GT(chi2, 10.0);  // far too even would mean no randomness
}

TEST(UniformSamplingTest, SameSeedGivesTheSameSamplesAndAnotherSeedOthers) {
  auto draws = [](uint64_t seed) {
    ReplayBuffer buffer(free_options(/*capacity=*/100, seed));
    for (uint64_t id = 0; id < 100; ++id) buffer.insert(make_transition(id));
    std::vector<Transition> batch;
    buffer.sample(64, batch);
    std::vector<uint64_t> ids;
    for (const Transition& t : batch) ids.push_back(t.episode_id);
    return ids;
  };
  EXPECT_EQ(draws(7), draws(7));
  EXPECT_NE(draws(7), draws(8));
}

class MixedSamplerTest : public ::testing::Test {
 protected:
  MixedSamplerTest()
      : train_(free_options(/*capacity=*/100, /*seed=*/1)),
        demo_(free_options(/*capacity=*/100, /*seed=*/2)) {}
  void fill_both() {
    for (uint64_t id = 0; id < 20; ++id) train_.insert(make_transition(id));
    for (uint64_t id = 0; id < 20; ++id) {
      Transition t = make_transition(1000 + id);
      t.from_demo_state = true;
      demo_.insert(t);
    }
  }
  ReplayBuffer train_;
  ReplayBuffer demo_;
};

TEST_F(MixedSamplerTest, DrawsTheConfiguredFractionFromTheDemoBuffer) {
  fill_both();
  MixedSampler sampler(train_, demo_, /*demo_fraction=*/0.3);
  std::vector<Transition> batch;
  const int batches = 1000, batch_size = 37;  // 0.3 * 37 = 11.1 per batch
  int demo_total = 0;
  for (int b = 0; b < batches; ++b) {
    const BatchSplit s = sampler.sample(batch_size, batch);
    ASSERT_TRUE(s.demo == 11 || s.demo == 12) << s.demo;
    for (size_t i = 0; i < batch.size(); ++i) {
      ASSERT_EQ(batch[i].from_demo_state, i < s.demo) << "demo items come first";
    }
    demo_total += static_cast<int>(s.demo);
  }
  // Binomial bound: mean n p, 5 sd of independent draws (the split is
  // deterministic and lands within 1 of the mean).
  const double n = batches * batch_size, p = 0.3;
  EXPECT_LT(std::abs(demo_total - n * p), 5 * std::sqrt(n * p * (1 - p)));
  EXPECT_LE(std::abs(demo_total - n * p), 1.0);
  EXPECT_EQ(demo_.stats().samples, demo_total);
  EXPECT_EQ(train_.stats().samples, n - demo_total);
}

TEST_F(MixedSamplerTest, FallsBackToTheTrainBufferWhileTheDemoBufferIsEmpty) {
  for (uint64_t id = 0; id < 5; ++id) train_.insert(make_transition(id));
  MixedSampler sampler(train_, demo_, /*demo_fraction=*/0.5);
  std::vector<Transition> batch;
  const BatchSplit s = sampler.sample(10, batch);
  EXPECT_EQ(s.demo, 0u);
  EXPECT_EQ(s.train, 10u);
}

TEST_F(MixedSamplerTest, FallsBackToTheDemoBufferWhileTheTrainBufferIsEmpty) {
  demo_.insert(make_transition(1));
  MixedSampler sampler(train_, demo_, /*demo_fraction=*/0.25);
  std::vector<Transition> batch;
  EXPECT_EQ(sampler.sample(8, batch).demo, 8u);
}

TEST_F(MixedSamplerTest, CannotSampleWhenEitherPartIsRateLimited) {
  BufferOptions limited = free_options(100, 3);
  limited.limiter.min_size_to_sample = 10;
  ReplayBuffer train(limited);
  for (uint64_t id = 0; id < 5; ++id) train.insert(make_transition(id));
  fill_both();
  MixedSampler sampler(train, demo_, /*demo_fraction=*/0.5);
  EXPECT_FALSE(sampler.can_sample(4));  // train holds 5 < 10
  std::vector<Transition> batch;
  EXPECT_THROW(sampler.sample(4, batch), std::logic_error);
  EXPECT_EQ(demo_.stats().samples, 0);  // nothing was drawn
}

}  // namespace
}  // namespace flatslide
