// The actor and learner cores (actor/actor.h, learner/learner.h), and the
// three of actor -> replay -> learner -> weights -> actor in one process.
#include <gtest/gtest.h>

#include <algorithm>

#include <functional>

#include "cluster_fixture.h"
#include "flatslide/atomic_dir.h"
#include "flatslide/replay_service.h"
#include "flatslide/weights_codec.h"

namespace flatslide {
namespace {

using namespace testing_support;

ActorConfig fixed_actor(uint32_t id) {
  ActorConfig c;
  c.id = id;
  c.curriculum = false;
  c.objects = 2;
  c.targets = 1;
  c.publish_every_transitions = 4;
  return c;
}

TEST(ActorCoreTest, EpisodesBecomeNumberedBatchesAndResults) {
  ActorCore actor(world(), fixed_actor(3), small_actor_model(), small_learned(), /*incarnation=*/42);
  int results = 0, transitions = 0;
  uint64_t expected_seq = 0;
  while (results < 3) {
    actor.step();
    protocol::TransitionBatch b;
    while (actor.take_batch(b)) {
      EXPECT_EQ(b.actor_id, 3u);
      EXPECT_EQ(b.incarnation, 42u);
      EXPECT_EQ(b.sequence, expected_seq++);
      EXPECT_LE(b.transitions.size(), 4u);
      EXPECT_EQ(protocol::validate(b), "");
      transitions += int(b.transitions.size());
    }
    protocol::EpisodeResult r;
    while (actor.take_episode(r)) {
      EXPECT_EQ(r.objects, 2);
      EXPECT_EQ(r.weights_version, 0u);  // random policy before any weights
      EXPECT_EQ(protocol::validate(r), "");
      ++results;
    }
  }
  EXPECT_EQ(transitions, actor.env_steps());  // n-step windows: one per step
}

TEST(ActorCoreTest, MismatchedWeightsAreRefusedAndTheOldOnesKept) {
  PerObjectTd3Config other = small_agent();
  other.actor.encoder = {16, 16};
  LearnerCore learner(world(), {}, small_learner_model(), small_learned(other),
                      fresh_dir("flatslide_mismatch"));
  ActorCore actor(world(), fixed_actor(0), small_actor_model(), small_learned(), 1);
  std::string error;
  EXPECT_FALSE(actor.set_weights(learner.next_weights(), &error));
  EXPECT_NE(error.find("architecture"), std::string::npos) << error;
  EXPECT_EQ(actor.weights_version(), 0u);
}

TEST(ActorCoreTest, ACorruptedBlobIsRefused) {
  LearnerCore learner(world(), {}, small_learner_model(), small_learned(), fresh_dir("flatslide_corrupt"));
  ActorCore actor(world(), fixed_actor(0), small_actor_model(), small_learned(), 1);
  protocol::WeightsPacket p = learner.next_weights();
  p.blob[p.blob.size() / 2] ^= 0x5a;
  std::string error;
  EXPECT_FALSE(actor.set_weights(p, &error));
  EXPECT_NE(error.find("checksum"), std::string::npos) << error;
}

TEST(ActorCoreTest, TheCurriculumBroadcastDecidesObjectCounts) {
  ActorConfig c = fixed_actor(0);
  c.curriculum = true;
  c.demo_starts = false;
  ActorCore actor(world(), c, small_actor_model(), small_learned(), 1);
  protocol::CurriculumBroadcast b;
  b.version = 5;
  b.state.mu = 4;
  b.state.epsilon = 0.1;
  b.state.delta = 0.1;
  std::string error;
  ASSERT_TRUE(actor.set_curriculum(b, &error)) << error;
  protocol::EpisodeResult r;
  int seen = 0;
  while (seen < 2) {
    actor.step();
    while (actor.take_episode(r)) {
      EXPECT_GE(r.objects, 3);  // N_t(4, 0.3) floored: 3 or 4 (max_objects 4)
      EXPECT_LE(r.objects, 4);
      EXPECT_EQ(r.curriculum_version, 5u);
      ++seen;
    }
  }
  b.state.mu = 7;  // outside this actor's [2, 4]
  EXPECT_FALSE(actor.set_curriculum(b, &error));
}

// A demonstration-state start runs the expert one action per step() call, so
// the process's loop (its heartbeat) is never held for a whole expert
// episode: every call advances the env steps or the expert steps by one.
TEST(ActorCoreTest, ADemonstrationStartTakesOneCallPerExpertAction) {
  ActorConfig c = fixed_actor(0);
  c.curriculum = true;
  c.demo_starts = true;
  ActorModel m = small_actor_model();
  m.curriculum.demo_eps_1 = m.curriculum.demo_eps_2 = 1.0;  // p_d = 1: every episode
  ActorCore actor(world(), c, m, small_learned(), 1);
  protocol::EpisodeResult r;
  int calls = 0, from_demo = 0;
  while (from_demo < 2 && calls < 400) {
    actor.step();
    ++calls;
    EXPECT_EQ(actor.env_steps() + actor.expert_steps(), calls);
    while (actor.take_episode(r)) from_demo += r.from_demo_state ? 1 : 0;
  }
  ASSERT_EQ(from_demo, 2);
  EXPECT_GE(actor.expert_steps(), 2 * actor.demo_starts());  // each took >= 2 expert actions
}

TEST(ActorCoreTest, EveryKthEpisodeIsGreedyOnceWeightsArrived) {
  ActorConfig c = fixed_actor(0);
  c.curriculum = true;
  c.demo_starts = false;
  c.greedy_every = 2;
  ActorCore actor(world(), c, small_actor_model(), small_learned(), 1);
  LearnerCore learner(world(), {}, small_learner_model(), small_learned(), fresh_dir("flatslide_greedy"));
  protocol::EpisodeResult r;
  std::vector<bool> greedy;
  while (greedy.size() < 2) {  // random policy: never greedy
    actor.step();
    while (actor.take_episode(r)) greedy.push_back(r.greedy);
  }
  EXPECT_EQ(greedy, (std::vector<bool>{false, false}));
  std::string error;
  ASSERT_TRUE(actor.set_weights(learner.next_weights(), &error)) << error;
  greedy.clear();
  while (greedy.size() < 4) {
    actor.step();
    while (actor.take_episode(r)) greedy.push_back(r.greedy);
  }
  // The episode under way when the weights came is not greedy; then every 2nd.
  int count = 0;
  for (bool g : greedy) count += g ? 1 : 0;
  EXPECT_GE(count, 1);
  EXPECT_LE(count, 2);
}

// A learner whose curriculum moves mu after a window of 4 counted episodes.
LearnerModel window_of_four() {
  LearnerModel m = small_learner_model();
  m.curriculum.window = 4;
  return m;
}

// A successful exploring episode at 2 objects.
protocol::EpisodeResult two_object_success() {
  protocol::EpisodeResult r;
  r.objects = 2;
  r.targets = 1;
  r.success = true;
  r.end = "success";
  return r;
}

TEST(LearnerCoreTest, OnlyGreedyEpisodesMeasureZeta) {
  LearnerCore learner(world(), {}, window_of_four(), small_learned(), fresh_dir("flatslide_learner_greedy"));
  protocol::EpisodeResult r = two_object_success();
  for (int i = 0; i < 8; ++i) learner.on_episode(r);  // exploring: not counted
  EXPECT_EQ(learner.curriculum_mu(), 2);
  r.greedy = true;
  for (int i = 0; i < 4; ++i) learner.on_episode(r);
  EXPECT_EQ(learner.curriculum_mu(), 3);
}

// The first `n` transitions a fresh actor (fixed scenes) publishes.
std::vector<Transition> actor_transitions(size_t n) {
  ActorCore actor(world(), fixed_actor(0), small_actor_model(), small_learned(), 1);
  std::vector<Transition> out;
  protocol::TransitionBatch b;
  while (out.size() < n) {
    actor.step();
    while (actor.take_batch(b)) out.insert(out.end(), b.transitions.begin(), b.transitions.end());
  }
  out.resize(n);
  return out;
}

TEST(LearnerCoreTest, WeightsAreDueAtStartAndEveryKUpdates) {
  LearnerConfig c;
  c.publish_every_updates = 3;
  c.batch_size = 8;
  LearnerCore learner(world(), c, small_learner_model(), small_learned(), fresh_dir("flatslide_learner_k"));
  EXPECT_TRUE(learner.weights_due());
  EXPECT_EQ(learner.next_weights().version, 1u);
  const std::vector<Transition> batch = actor_transitions(8);
  int published = 0;
  for (int i = 0; i < 9; ++i) {
    learner.train(batch, 0);
    if (learner.weights_due()) {
      learner.next_weights();
      ++published;
    }
  }
  EXPECT_EQ(published, 3);  // after updates 3, 6, 9
}

TEST(LearnerCoreTest, DemoStartEpisodesDoNotMoveTheCurriculum) {
  LearnerCore learner(world(), {}, window_of_four(), small_learned(), fresh_dir("flatslide_learner_demo"));
  protocol::EpisodeResult r = two_object_success();
  r.from_demo_state = true;
  r.greedy = true;
  for (int i = 0; i < 8; ++i) learner.on_episode(r);
  EXPECT_EQ(learner.curriculum_mu(), 2);
  r.from_demo_state = false;
  for (int i = 0; i < 4; ++i) learner.on_episode(r);
  EXPECT_EQ(learner.curriculum_mu(), 3);
  EXPECT_TRUE(learner.curriculum_due());
  EXPECT_EQ(learner.next_curriculum().state.mu, 3);
  EXPECT_FALSE(learner.curriculum_due());
}

TEST(LearnerCoreTest, ACheckpointRestoresWeightsCountersAndCurriculum) {
  const auto dir = fresh_dir("flatslide_learner_ckpt");
  LearnerModel m = small_learner_model();
  m.curriculum.window = 2;
  LearnerCore a(world(), {}, m, small_learned(), dir / "a");
  protocol::EpisodeResult r;
  r.objects = 2;
  r.success = true;
  r.end = "success";
  r.actions = 3;
  r.greedy = true;
  for (int i = 0; i < 2; ++i) a.on_episode(r);
  a.save(dir / "checkpoint");
  LearnerCore b(world(), {}, m, small_learned(), dir / "b");
  b.load(dir / "checkpoint");
  EXPECT_EQ(b.counters().episodes, 2);
  EXPECT_EQ(b.counters().env_steps, 6);
  EXPECT_EQ(b.curriculum_mu(), a.curriculum_mu());
  EXPECT_EQ(b.next_weights().blob, a.next_weights().blob);
}

// What the learner program does on --resume (load_with_fallback): a newest
// checkpoint whose networks file is cut short gives way to the previous
// generation, and the note says which file failed.
TEST(LearnerCoreTest, AHalfWrittenCheckpointFallsBackToThePreviousOne) {
  const auto dir = fresh_dir("flatslide_learner_fallback");
  LearnerCore a(world(), {}, small_learner_model(), small_learned(), dir / "a");
  protocol::EpisodeResult r;
  r.objects = 2;
  r.end = "fell";
  r.actions = 2;
  a.on_episode(r);
  a.save(dir / "checkpoint");  // 1 episode: becomes checkpoint.old
  a.on_episode(r);
  a.save(dir / "checkpoint");  // 2 episodes
  std::filesystem::path weights;
  for (const auto& e : std::filesystem::directory_iterator(dir / "checkpoint" / "agent")) {
    if (e.path().extension() == ".bin") weights = e.path();
  }
  ASSERT_FALSE(weights.empty());
  std::filesystem::resize_file(weights, std::filesystem::file_size(weights) / 2);
  LearnerCore b(world(), {}, small_learner_model(), small_learned(), dir / "b");
  std::string note;
  load_with_fallback(
      dir / "checkpoint", [&](const std::filesystem::path& p) { b.load(p); },
      [&](const std::string& why) { note = why; });
  EXPECT_EQ(b.counters().episodes, 1);
  EXPECT_NE(note.find(weights.filename().string()), std::string::npos) << note;
  EXPECT_NE(note.find("checkpoint.old"), std::string::npos) << note;
}

// A checkpoint with a cut networks file: load() throws and the core keeps
// its own weights, counters and curriculum (the checkpoint's differ in all).
TEST(LearnerCoreTest, AFailedLoadLeavesTheCoreAsItWas) {
  const auto dir = fresh_dir("flatslide_learner_atomic");
  LearnerConfig c;
  c.batch_size = 8;
  LearnerModel m = small_learner_model();
  m.curriculum.window = 2;
  LearnerCore a(world(), c, m, small_learned(), dir / "a");
  const std::vector<Transition> batch = actor_transitions(8);
  for (int i = 0; i < 3; ++i) a.train(batch, 0);
  protocol::EpisodeResult r;
  r.objects = 2;
  r.success = true;
  r.end = "success";
  r.actions = 3;
  r.greedy = true;
  for (int i = 0; i < 2; ++i) a.on_episode(r);
  a.save(dir / "checkpoint");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "checkpoint" / "agent")) {
    if (e.path().extension() == ".bin") files.push_back(e.path());
  }
  ASSERT_GE(files.size(), 2u);
  std::sort(files.begin(), files.end());
  std::filesystem::resize_file(files.back(), std::filesystem::file_size(files.back()) / 2);

  LearnerCore fresh(world(), c, m, small_learned(), dir / "b");
  const std::string blob_before = fresh.next_weights().blob;
  const int mu_before = fresh.curriculum_mu();
  ASSERT_NE(mu_before, a.curriculum_mu());
  ASSERT_FALSE(blob_before == a.next_weights().blob);
  EXPECT_THROW(fresh.load(dir / "checkpoint"), std::exception);
  EXPECT_TRUE(fresh.next_weights().blob == blob_before) << "the weights changed";
  EXPECT_EQ(fresh.curriculum_mu(), mu_before);
  EXPECT_EQ(fresh.counters().episodes, 0);
  EXPECT_EQ(fresh.counters().updates, 0);
}

// actor -> replay -> learner -> weights -> actor, all in this process: the
// replay's first batch once it holds min_size transitions, a batch of 8 at
// every env step, weights to the actor every 5 updates.
struct Pipeline {
  ReplayService replay;
  LearnerCore learner;
  ActorCore actor;
  uint64_t request = 0;

  static ReplayConfig replay_config(int64_t min_size) {
    ReplayConfig rc;
    rc.min_size_to_sample = min_size;
    rc.samples_per_insert = 8;
    rc.samples_per_insert_tolerance = 64;
    return rc;
  }
  static LearnerConfig learner_config() {
    LearnerConfig lc;
    lc.batch_size = 8;
    lc.publish_every_updates = 5;
    lc.curriculum = false;
    return lc;
  }
  Pipeline(int64_t min_size, std::unique_ptr<Agent> learns, std::unique_ptr<Agent> acts,
           const std::string& dir)
      : replay(replay_config(min_size), {}),
        learner(world(), learner_config(), small_learner_model(), std::move(learns),
                fresh_dir(dir)),
        actor(world(), fixed_actor(0), small_actor_model(), std::move(acts), 1) {}

  // `steps` env steps; every batch the actor publishes passes `seen` first.
  void run(int steps, const std::function<void(const protocol::TransitionBatch&)>& seen = {}) {
    for (int step = 0; step < steps; ++step) {
      actor.step();
      protocol::TransitionBatch b;
      while (actor.take_batch(b)) {
        if (seen) seen(b);
        EXPECT_EQ(replay.receive(b), "");
      }
      protocol::EpisodeResult r;
      while (actor.take_episode(r)) learner.on_episode(r);
      replay.drain();
      const auto reply = replay.sample({0, ++request, 8});
      if (reply.status == protocol::SampleStatus::kOk) learner.train(reply.transitions, reply.demo_count);
      if (learner.weights_due()) {
        std::string error;
        EXPECT_TRUE(actor.set_weights(learner.next_weights(), &error)) << error;
      }
    }
  }
};

TEST(PipelineTest, TrainingAdvancesAndWeightsReachTheActor) {
  Pipeline p(/*min_size=*/20, small_learned(), small_learned(), "flatslide_pipeline");
  p.run(120);
  EXPECT_GT(p.learner.counters().updates, 50);
  EXPECT_GT(p.actor.weights_version(), 5u);
  EXPECT_GT(p.learner.counters().episodes, 5);
  EXPECT_EQ(p.replay.figures().lost_batches, 0u);
}

// The cores know the Agent interface only: every baseline runs through
// actor -> replay -> learner -> weights -> actor as the paper's method does.
class EveryAlgorithmTest : public ::testing::TestWithParam<Algorithm> {};

TEST_P(EveryAlgorithmTest, RunsThroughTheCoresAndItsWeightsReachTheActor) {
  const std::string name(algorithm_name(GetParam()));
  Pipeline p(/*min_size=*/12, small_agent_of(GetParam()), small_agent_of(GetParam()),
             "flatslide_every_" + name);
  bool pressed = false;  // ArbitraryTD3's transitions carry its own primitive
  p.run(60, [&](const protocol::TransitionBatch& b) {
    for (const Transition& t : b.transitions) pressed = pressed || t.action.is_press;
  });
  EXPECT_GT(p.learner.counters().updates, 20);
  EXPECT_GT(p.actor.weights_version(), 3u);
  EXPECT_EQ(p.learner.agent().algorithm(), GetParam());
  EXPECT_EQ(pressed, GetParam() == Algorithm::kArbitraryTd3);
}

TEST(EveryAlgorithmTest, WeightsOfAnotherAlgorithmAreRefused) {
  LearnerCore learner(world(), {}, small_learner_model(), small_agent_of(Algorithm::kPdqn),
                      fresh_dir("flatslide_other_algorithm"));
  ActorCore actor(world(), fixed_actor(0), small_actor_model(), small_learned(), 1);
  std::string error;
  EXPECT_FALSE(actor.set_weights(learner.next_weights(), &error));
  EXPECT_NE(error.find("architecture"), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(Baselines, EveryAlgorithmTest,
                         ::testing::Values(Algorithm::kPdqn, Algorithm::kMpdqn, Algorithm::kQtd3,
                                           Algorithm::kArbitraryTd3),
                         [](const auto& info) { return std::string(algorithm_name(info.param)); });

}  // namespace
}  // namespace flatslide
