// The replay service's core (replay/replay_service.h): sequence checks,
// back-pressure, the rate limiter, sample statuses and snapshots.
#include <gtest/gtest.h>

#include <fstream>

#include "../replay/replay_test_util.h"
#include "cluster_fixture.h"
#include "flatslide/replay_service.h"

namespace flatslide {
namespace {

using protocol::SampleStatus;

ReplayConfig small_replay() {
  ReplayConfig c;
  c.capacity_transitions = 1000;
  c.min_size_to_sample = 10;
  c.samples_per_insert = 4;
  c.samples_per_insert_tolerance = 16;
  c.demo_fraction = 0.25;
  return c;
}

protocol::TransitionBatch batch(uint32_t actor, uint64_t incarnation, uint64_t seq, int n) {
  protocol::TransitionBatch b;
  b.actor_id = actor;
  b.incarnation = incarnation;
  b.sequence = seq;
  for (int i = 0; i < n; ++i) b.transitions.push_back(testing::make_transition(seq * 100 + i));
  return b;
}

TEST(ReplayServiceTest, GapsAreCountedAsLostAndRepeatsDropped) {
  ReplayService s(small_replay(), {});
  s.receive(batch(1, 7, 0, 2));
  s.receive(batch(1, 7, 3, 2));  // 1 and 2 lost
  s.receive(batch(1, 7, 3, 2));  // repeat
  s.receive(batch(1, 9, 0, 2));  // restarted actor: a new incarnation starts at 0
  const auto f = s.figures();
  EXPECT_EQ(f.lost_batches, 2u);
  EXPECT_EQ(f.duplicate_batches, 1u);
  EXPECT_EQ(f.pending, 6u);
}

TEST(ReplayServiceTest, InvalidTransitionsAreRejectedAndCounted) {
  ReplayService s(small_replay(), {});
  auto b = batch(1, 1, 0, 3);
  b.transitions[1].n_step_return = std::nan("");
  s.receive(b);
  EXPECT_EQ(s.figures().rejected_transitions, 1u);
  EXPECT_EQ(s.figures().pending, 2u);
}

TEST(ReplayServiceTest, TheRateLimiterHoldsInsertsBackUntilSamplesCatchUp) {
  ReplayService s(small_replay(), {/*pending_limit=*/20});
  for (uint64_t q = 0; q < 10; ++q) s.receive(batch(1, 1, q, 5));  // 50 transitions
  EXPECT_FALSE(s.accepting());
  // Filling to min_size (10) is free; then (I + 1) * 4 - S <= 10 * 4 + 16 allows 4 more.
  EXPECT_EQ(s.drain(), 14u);
  EXPECT_EQ(s.drain(), 0u);
  protocol::SampleRequest req{0, 1, 8};
  const auto reply = s.sample(req);
  ASSERT_EQ(reply.status, SampleStatus::kOk);
  EXPECT_EQ(reply.transitions.size(), 8u);
  EXPECT_GT(s.drain(), 0u);  // the samples made room
}

TEST(ReplayServiceTest, RepliesSayWhyNotAndMixDemonstrations) {
  ReplayService s(small_replay(), {});
  protocol::SampleRequest req{0, 1, 8};
  EXPECT_EQ(s.sample(req).status, SampleStatus::kNotReady);
  std::vector<Transition> demos;
  for (int i = 0; i < 20; ++i) demos.push_back(testing::make_transition(900 + i));
  s.add_demonstrations(demos);
  for (uint64_t q = 0; q < 3; ++q) s.receive(batch(1, 1, q, 5));
  s.drain();
  const auto ok = s.sample(req);
  ASSERT_EQ(ok.status, SampleStatus::kOk);
  EXPECT_EQ(ok.demo_count, 2u);  // floor(0.25 * 8)
  EXPECT_EQ(ok.figures.demo_size, 20u);
  // 14 inserted (the limiter holds one back) allow 14 * 4 - (10 * 4 - 16) = 32
  // train samples: 4 more batches of 6 train after the first.
  int more = 0;
  while (s.sample(req).status == SampleStatus::kOk && more < 100) ++more;
  EXPECT_EQ(more, 4);
  EXPECT_EQ(s.sample(req).status, SampleStatus::kRetry);
}

TEST(ReplayServiceTest, ASnapshotResumesTheSameSampleSequence) {
  const auto dir = testing_support::fresh_dir("flatslide_replay_snapshot");
  ReplayService a(small_replay(), {});
  for (uint64_t q = 0; q < 6; ++q) a.receive(batch(2, 5, q, 5));
  a.drain();
  a.save(dir);
  ReplayService b(small_replay(), {});
  b.load(dir);
  EXPECT_EQ(a.figures().train_size, b.figures().train_size);
  EXPECT_EQ(a.figures().pending, b.figures().pending);
  EXPECT_EQ(a.figures().inserts, b.figures().inserts);
  protocol::SampleRequest req{0, 1, 4};
  const auto ra = a.sample(req), rb = b.sample(req);
  ASSERT_EQ(ra.status, SampleStatus::kOk);
  ASSERT_EQ(ra.transitions.size(), rb.transitions.size());
  for (size_t i = 0; i < ra.transitions.size(); ++i) {
    EXPECT_TRUE(ra.transitions[i] == rb.transitions[i]);
  }
  b.receive(batch(2, 5, 6, 1));  // the sequence continues: nothing lost or repeated
  EXPECT_EQ(b.figures().lost_batches, 0u);
  EXPECT_EQ(b.figures().duplicate_batches, 0u);
}

// A snapshot whose last buffer file is corrupt is refused naming the file,
// and the service keeps its own buffers, counters and sequences.
TEST(ReplayServiceTest, AFailedLoadLeavesTheServiceAsItWas) {
  const auto dir = testing_support::fresh_dir("flatslide_replay_bad_snapshot");
  ReplayService a(small_replay(), {});
  for (uint64_t q = 0; q < 6; ++q) a.receive(batch(2, 5, q, 5));
  a.drain();
  a.save(dir);
  {
    std::fstream f(dir / "demo.replay", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(12);
    f.put('\x7f');  // inside the header's counters: the checksum no longer matches
  }
  ReplayService b(small_replay(), {});
  b.receive(batch(4, 1, 0, 3));
  b.receive(batch(4, 1, 2, 3));  // one batch lost
  b.drain();
  const protocol::ReplayFigures before = b.figures();
  try {
    b.load(dir);
    FAIL() << "a corrupt demo.replay was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("demo.replay"), std::string::npos) << e.what();
  }
  const protocol::ReplayFigures after = b.figures();
  EXPECT_EQ(after.train_size, before.train_size);
  EXPECT_EQ(after.inserts, before.inserts);
  EXPECT_EQ(after.lost_batches, 1u);
  EXPECT_EQ(after.pending, before.pending);
  b.receive(batch(4, 1, 3, 1));  // actor 4's sequence is still this service's
  EXPECT_EQ(b.figures().lost_batches, 1u);
  EXPECT_EQ(b.figures().duplicate_batches, 0u);
}

TEST(ReplayServiceTest, AMissingSnapshotIsAClearError) {
  ReplayService s(small_replay(), {});
  try {
    s.load(testing_support::fresh_dir("flatslide_no_snapshot"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("service.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flatslide
