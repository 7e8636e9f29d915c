#include <gtest/gtest.h>

#include <cmath>

#include "flatslide/rate_limiter.h"
#include "flatslide/replay_rng.h"

namespace flatslide {
namespace {

RateLimiter limiter(double spi, double tolerance, int64_t min_size) {
  return RateLimiter(RateLimiterConfig{spi, tolerance, min_size});
}

TEST(RateLimiterTest, BlocksSamplesUntilMinSizeReached) {
  RateLimiter r = limiter(/*spi=*/1.0, /*tolerance=*/100.0, /*min_size=*/3);
  r.on_insert(2);
  EXPECT_FALSE(r.can_sample(1));
  r.on_insert(1);
  EXPECT_TRUE(r.can_sample(1));
}

TEST(RateLimiterTest, AllowsInsertsFreelyUntilMinSizeReached) {
  // A ratio so high that any insert beyond the minimum waits for samples.
  RateLimiter r = limiter(/*spi=*/1000.0, /*tolerance=*/500.0, /*min_size=*/5);
  EXPECT_TRUE(r.can_insert(5));
  r.on_insert(5);
  EXPECT_FALSE(r.can_insert(1));
}

TEST(RateLimiterTest, BlocksInsertsWhenSamplesLagBeyondTolerance) {
  RateLimiter r = limiter(/*spi=*/2.0, /*tolerance=*/4.0, /*min_size=*/10);
  r.on_insert(10);
  // Window for S: 2 * (I - 10) - 4 <= S <= 2 * (I - 10) + 4.
  EXPECT_TRUE(r.can_insert(2));   // 2 * 12 - 0 = 24 <= 20 + 4
  EXPECT_FALSE(r.can_insert(3));  // 26 > 24
  r.on_insert(2);
  EXPECT_FALSE(r.can_insert(1));
}

TEST(RateLimiterTest, LetsInsertsThroughOnceSamplesCatchUp) {
  RateLimiter r = limiter(/*spi=*/2.0, /*tolerance=*/4.0, /*min_size=*/10);
  r.on_insert(12);
  ASSERT_FALSE(r.can_insert(1));
  r.on_sample(2);
  EXPECT_TRUE(r.can_insert(1));
}

TEST(RateLimiterTest, BlocksSamplesWhenTheyRunAheadOfInserts) {
  RateLimiter r = limiter(/*spi=*/2.0, /*tolerance=*/4.0, /*min_size=*/10);
  r.on_insert(10);
  EXPECT_TRUE(r.can_sample(4));   // 20 - 4 >= 20 - 4
  EXPECT_FALSE(r.can_sample(5));
  r.on_sample(4);
  EXPECT_FALSE(r.can_sample(1));
  r.on_insert(1);                 // each insert buys two samples
  EXPECT_TRUE(r.can_sample(2));
  EXPECT_FALSE(r.can_sample(3));
}

TEST(RateLimiterTest, HoldsTheRatioWithinToleranceUnderAnyInterleaving) {
  // An actor inserting chunks of 3 and a learner sampling batches of 32,
  // each trying in random order; the window is wide enough for both.
  const double spi = 4, tolerance = 64;
  const int64_t min_size = 50, chunk = 3, batch = 32;
  RateLimiter r = limiter(spi, tolerance, min_size);
  ReplayRng rng(/*seed=*/99);
  int64_t blocked_both = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool actor_first = rng.below(2) == 0;
    if (actor_first && r.can_insert(chunk)) r.on_insert(chunk);
    else if (r.can_sample(batch)) r.on_sample(batch);
    else if (r.can_insert(chunk)) r.on_insert(chunk);
    else ++blocked_both;
    const RateLimiterCounters& c = r.counters();
    if (c.inserts >= min_size) {
      const double drift = static_cast<double>(c.samples) - spi * (c.inserts - min_size);
      ASSERT_LE(std::abs(drift), tolerance + spi * chunk) << "at call " << i;
    }
  }
  EXPECT_EQ(blocked_both, 0);  // never deadlocked
  const RateLimiterCounters& c = r.counters();
  EXPECT_NEAR(static_cast<double>(c.samples) / (c.inserts - min_size), spi, 0.05);
}

TEST(RateLimiterTest, ZeroSamplesPerInsertOnlyEnforcesMinSize) {
  RateLimiter r = limiter(/*spi=*/0.0, /*tolerance=*/0.0, /*min_size=*/2);
  r.on_insert(1);
  EXPECT_FALSE(r.can_sample(1));
  r.on_insert(1);
  EXPECT_TRUE(r.can_sample(1000000));
  r.on_sample(1000000);
  EXPECT_TRUE(r.can_insert(1000000));
}

TEST(RateLimiterTest, DeletesShrinkTheSizeThatMinSizeChecks) {
  RateLimiter r = limiter(/*spi=*/1.0, /*tolerance=*/10.0, /*min_size=*/3);
  r.on_insert(3);
  r.on_delete(1);
  EXPECT_FALSE(r.can_sample(1));
}

TEST(RateLimiterTest, RejectsAToleranceNarrowerThanOneInsert) {
  EXPECT_EQ(validate(RateLimiterConfig{/*spi=*/8.0, /*tolerance=*/3.0, /*min_size=*/1}),
            "samples_per_insert_tolerance 3.000000 is below max(1, samples_per_insert) / 2 "
            "(one insert would overshoot the window)");
  EXPECT_THROW(limiter(/*spi=*/1.0, /*tolerance=*/1.0, /*min_size=*/0), std::invalid_argument);
  EXPECT_THROW(limiter(/*spi=*/-1.0, /*tolerance=*/1.0, /*min_size=*/1), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
