// Every message type through DDS between two Nodes of one process, compared
// field by field (doubles exactly); late joiners of weights; reply topics
// per learner.
#include <gtest/gtest.h>

#include "test_util.h"

namespace flatslide::transport::test {
namespace {

class RoundTrip : public ::testing::Test {
 protected:
  RoundTrip() : a_(test_config(), "a"), b_(test_config(), "b") {}

  // Writes `m` on `w`, receives it on `r`, expects it unchanged.
  template <class W, class R, class T>
  void expect_round_trip(W w, R r, const T& m) {
    ASSERT_TRUE(matched(w, r)) << w.topic();
    ASSERT_TRUE(w.write(m)) << w.last_error();
    T got;
    ASSERT_TRUE(receive(r, got)) << r.topic();
    EXPECT_TRUE(same(m, got)) << r.topic();
    EXPECT_EQ(r.rejected(), 0u) << r.last_rejection();
  }

  Node a_, b_;
  std::mt19937_64 rng_{42};
};

TEST_F(RoundTrip, TransitionBatch) {
  expect_round_trip(a_.transitions_writer(), b_.transitions_reader(), random_batch(rng_, 32, 6));
}

TEST_F(RoundTrip, EpisodeResult) {
  protocol::EpisodeResult m{4, rng_(), 9, 6, 2, true, 5, false, true, "success", 12, 3, -4.0 / 3,
                            /*greedy=*/true};
  expect_round_trip(a_.episodes_writer(), b_.episodes_reader(), m);
}

TEST_F(RoundTrip, WeightsPacket) {
  expect_round_trip(a_.weights_writer(), b_.weights_reader(), random_weights(rng_, 2 << 20, 7));
}

TEST_F(RoundTrip, CurriculumBroadcast) {
  protocol::CurriculumBroadcast m;
  m.version = 3;
  m.state.mu = 5;
  m.state.paper_targets = 2;
  m.state.zeta = 0.7;
  m.state.epsilon = 0.1 / 3;
  m.state.delta = 0.2;
  m.state.episodes = 1234;
  m.state.window_objects = {5, 4, 6};
  m.state.window_successes = {true, false, true};
  m.state.rng = "1 2 3";
  expect_round_trip(a_.curriculum_writer(), b_.curriculum_reader(), m);
}

TEST_F(RoundTrip, SampleRequest) {
  expect_round_trip(a_.sample_request_writer(), b_.sample_request_reader(), protocol::SampleRequest{2, 99, 128});
}

TEST_F(RoundTrip, SampleReply) {
  expect_round_trip(a_.sample_reply_writer(2), b_.sample_reply_reader(2), random_reply(rng_, 2, 128, 9));
}

TEST_F(RoundTrip, Command) {
  protocol::Command m{protocol::Command::Kind::kCheckpoint, 8, "/tmp/ckpt/replay"};
  expect_round_trip(a_.command_writer(), b_.command_reader(), m);
}

TEST_F(RoundTrip, StatusReport) {
  protocol::StatusReport m{"replay", 1, rng_(), 12.5, {{"train_size", 1e5}, {"inserts_per_s", 0.1}}, "running"};
  expect_round_trip(a_.status_writer(), b_.status_reader(), m);
}

TEST_F(RoundTrip, EvalReport) {
  protocol::EvalReport m{12, 3000, "r3", 50, 0.94, 2.1, 1};
  expect_round_trip(a_.eval_writer(), b_.eval_reader(), m);
}

TEST_F(RoundTrip, LateWeightsReaderGetsTheLastSample) {
  auto w = a_.weights_writer();
  ASSERT_TRUE(w.write(random_weights(rng_, 2 << 20, 1)));
  const protocol::WeightsPacket last = random_weights(rng_, 2 << 20, 2);
  ASSERT_TRUE(w.write(last));
  auto r = b_.weights_reader();  // joins after both publishes
  protocol::WeightsPacket got;
  ASSERT_TRUE(receive(r, got));
  EXPECT_TRUE(same(last, got));
  EXPECT_FALSE(r.take(got));  // only the last one is kept
}

TEST_F(RoundTrip, ReplyTopicsPerLearnerDoNotCross) {
  auto w1 = a_.sample_reply_writer(1), w2 = a_.sample_reply_writer(2);
  auto r1 = b_.sample_reply_reader(1), r2 = b_.sample_reply_reader(2);
  ASSERT_TRUE(matched(w1, r1) && matched(w2, r2));
  EXPECT_EQ(w1.matched(), 1);
  EXPECT_EQ(w2.matched(), 1);
  ASSERT_TRUE(w1.write(random_reply(rng_, 1, 4, 3)));
  ASSERT_TRUE(w2.write(random_reply(rng_, 2, 4, 3)));
  protocol::SampleReply got1, got2;
  ASSERT_TRUE(receive(r2, got2));
  ASSERT_TRUE(receive(r1, got1));
  EXPECT_EQ(got1.learner_id, 1u);
  EXPECT_EQ(got2.learner_id, 2u);
  EXPECT_FALSE(r1.take(got1));
  EXPECT_FALSE(r2.take(got2));
}

TEST_F(RoundTrip, EndpointsMoveAndOutliveTheNode) {
  auto w = a_.eval_writer();
  Reader<protocol::EvalReport> r;
  {
    Node c(test_config(), "c");
    r = c.eval_reader();
  }  // the reader keeps c's participant alive
  Writer<protocol::EvalReport> moved = std::move(w);
  ASSERT_TRUE(matched(moved, r));
  const protocol::EvalReport m{1, 2, "c9", 10, 0.5, 6.0, 0};
  ASSERT_TRUE(moved.write(m));
  protocol::EvalReport got;
  ASSERT_TRUE(receive(r, got));
  EXPECT_TRUE(same(m, got));
}

}  // namespace
}  // namespace flatslide::transport::test
