#include <gtest/gtest.h>

#include <limits>

#include "flatslide/replay_buffer.h"
#include "replay_test_util.h"

namespace flatslide {
namespace {

using testing::make_transition;

// Caps as given, sampling allowed from one item on, no ratio.
BufferOptions options(std::size_t transitions, std::size_t bytes) {
  BufferOptions o;
  o.capacity_transitions = transitions;
  o.capacity_bytes = bytes;
  o.limiter.samples_per_insert = 0;
  o.limiter.min_size_to_sample = 1;
  return o;
}

std::size_t bytes_of_contents(const ReplayBuffer& b) {
  std::size_t sum = 0;
  for (std::size_t i = 0; i < b.size(); ++i) sum += approx_bytes(b.at(i));
  return sum;
}

TEST(ReplayBufferTest, EvictsTheOldestWhenTheCountCapIsExceeded) {
  ReplayBuffer buffer(options(/*transitions=*/3, /*bytes=*/1 << 20));
  for (uint64_t id = 0; id < 5; ++id) buffer.insert(make_transition(id));
  ASSERT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.at(0).episode_id, 2u);
  EXPECT_EQ(buffer.at(2).episode_id, 4u);
  const BufferStats s = buffer.stats();
  EXPECT_EQ(s.inserts, 5);
  EXPECT_EQ(s.evictions, 2);
  EXPECT_EQ(s.bytes, bytes_of_contents(buffer));
}

TEST(ReplayBufferTest, EvictsTheOldestWhenTheByteCapIsExceeded) {
  const std::size_t cap = 2 * max_transition_bytes();
  ReplayBuffer buffer(options(/*transitions=*/1000, cap));
  const std::size_t small = approx_bytes(make_transition(0, /*objects=*/1));
  const uint64_t fit = cap / small;  // this many 1-object transitions fit
  for (uint64_t id = 0; id < fit + 3; ++id) buffer.insert(make_transition(id, 1));
  EXPECT_EQ(buffer.size(), fit);
  EXPECT_EQ(buffer.at(0).episode_id, 3u);
  EXPECT_LE(buffer.bytes(), cap);
  // A 32-object transition makes room for itself by evicting small ones.
  buffer.insert(make_transition(999, kMaxObjects));
  EXPECT_LE(buffer.bytes(), cap);
  EXPECT_EQ(buffer.bytes(), bytes_of_contents(buffer));
  EXPECT_EQ(buffer.at(buffer.size() - 1).episode_id, 999u);
  EXPECT_EQ(buffer.stats().evictions, static_cast<int64_t>(fit + 4 - buffer.size()));
}

TEST(ReplayBufferTest, RefusesAnInvalidTransitionAndKeepsItsContents) {
  ReplayBuffer buffer(options(10, 1 << 20));
  buffer.insert(make_transition(1));
  Transition bad = make_transition(2);
  bad.reward.total = std::numeric_limits<double>::quiet_NaN();
  try {
    buffer.insert(bad);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ReplayBuffer::insert: reward.total is nan");
  }
  EXPECT_EQ(buffer.size(), 1u);
  EXPECT_EQ(buffer.stats().inserts, 1);
}

TEST(ReplayBufferTest, SamplesIntoACallerVectorAtAnOffset) {
  ReplayBuffer buffer(options(10, 1 << 20));
  EXPECT_FALSE(buffer.can_sample(1));  // empty
  std::vector<Transition> out;
  EXPECT_THROW(buffer.sample(1, out), std::logic_error);
  buffer.insert(make_transition(42, 2));
  out.resize(3, make_transition(0));
  buffer.sample(/*n=*/2, out, /*offset=*/3);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].episode_id, 0u);
  EXPECT_EQ(out[3], buffer.at(0));
  EXPECT_EQ(out[4], buffer.at(0));
  EXPECT_EQ(buffer.stats().samples, 2);
}

TEST(ReplayBufferTest, RateLimitedInsertThrowsWhenBlocked) {
  BufferOptions o = options(100, 1 << 20);
  o.limiter = {/*samples_per_insert=*/1.0, /*tolerance=*/1.0, /*min_size_to_sample=*/2};
  ReplayBuffer buffer(o);
  buffer.insert(make_transition(0));
  buffer.insert(make_transition(1));
  buffer.insert(make_transition(2));  // diff 3 <= 2 + 1
  EXPECT_FALSE(buffer.can_insert(1));
  EXPECT_THROW(buffer.insert(make_transition(3)), std::logic_error);
  std::vector<Transition> out;
  buffer.sample(1, out);
  EXPECT_TRUE(buffer.can_insert(1));
}

TEST(ReplayBufferTest, RejectsOptionsThatCannotWork) {
  EXPECT_THROW(ReplayBuffer(options(0, 1 << 20)), std::invalid_argument);
  EXPECT_THROW(ReplayBuffer(options(10, 100)), std::invalid_argument);  // < one transition
  BufferOptions o = options(10, 1 << 20);
  o.limiter.min_size_to_sample = 11;
  EXPECT_EQ(validate(o), "min_size_to_sample 11 exceeds capacity_transitions 10");
  EXPECT_THROW(ReplayBuffer(options(10, 1 << 20), nullptr), std::invalid_argument);
}

TEST(ReplayConfigTest, DefaultsAreValidAndSplitIntoTrainAndDemoBuffers) {
  const ReplayConfig c;
  EXPECT_EQ(validate(c), "");
  EXPECT_EQ(c.capacity_transitions, 200000u);
  EXPECT_EQ(c.capacity_bytes, 512u << 20);
  const BufferOptions train = train_buffer_options(c);
  const BufferOptions demo = demo_buffer_options(c);
  EXPECT_EQ(train.limiter.samples_per_insert, 8.0);
  EXPECT_EQ(train.limiter.min_size_to_sample, 1000);
  EXPECT_EQ(demo.limiter.samples_per_insert, 0.0);
  EXPECT_EQ(demo.limiter.min_size_to_sample, 1);
  EXPECT_NE(train.seed, demo.seed);
  ReplayConfig bad;
  bad.demo_fraction = 1.5;
  EXPECT_EQ(validate(bad), "demo_fraction 1.500000 is outside [0, 1]");
}

}  // namespace
}  // namespace flatslide
