// Every algorithm (agent.h) through the in-process trainer: a short run
// trains, writes finite metrics and a checkpoint; ArbitraryTD3 (press
// transitions in the replay snapshot) resumes exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "flatslide/trainer.h"

namespace flatslide {
namespace {

TrainerConfig short_run(const std::string& dir, int64_t steps) {
  TrainerConfig t;
  t.wall_minutes = 0;
  t.demo_episodes = 0;
  t.eval_suite = "";
  t.env_steps = steps;
  t.objects = 2;
  t.targets = 1;
  t.warmup_steps = 40;
  t.batch_size = 16;
  t.updates_per_step = 1;
  t.eval_every_steps = 0;
  t.eval_episodes = 2;
  t.log_every_updates = 10;
  t.out_dir = dir;
  t.progress = false;
  return t;
}

AgentConfig small(Algorithm a) {
  AgentConfig c;
  c.algorithm = a;
  c.td3.actor = {{64, 64}, {64}, false};
  c.td3.critic = {{64, 64}, {64}, false};
  c.baseline = {3, {64, 64}, {64, 64}};
  return c;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class AlgorithmRunTest : public ::testing::TestWithParam<Algorithm> {};

TEST_P(AlgorithmRunTest, ShortRunTrainsWithFiniteLosses) {
  const std::string dir = ::testing::TempDir() + "/flatslide_algo_run_" +
                          std::string(algorithm_name(GetParam()));
  std::filesystem::remove_all(dir);
  InProcessTrainer trainer(AppConfig{}, short_run(dir, 200), small(GetParam()),
                           ObservationConfig{}, ReplayConfig{});
  const EvalResult r = trainer.run();
  EXPECT_EQ(r.episodes, 2);
  // One update per step once the buffer holds the 40 warm-up transitions;
  // the buffer lags the steps by the n-step window's pending transitions.
  EXPECT_GE(trainer.learner().updates(), 200 - 40 - (ReplayConfig{}.n_step - 1));
  const std::string metrics = read_all(dir + "/metrics.jsonl");
  EXPECT_NE(metrics.find("\"type\":\"update\""), std::string::npos);
  EXPECT_EQ(metrics.find("nan"), std::string::npos);
  EXPECT_EQ(metrics.find("inf"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint/agent/agent.txt"));
  EXPECT_EQ(GetParam() == Algorithm::kPerObjectTd3, [&] {
    try {
      trainer.agent();
      return true;
    } catch (const std::logic_error&) {
      return false;
    }
  }());
}

INSTANTIATE_TEST_SUITE_P(All, AlgorithmRunTest,
                         ::testing::Values(Algorithm::kPerObjectTd3, Algorithm::kPdqn, Algorithm::kMpdqn,
                                           Algorithm::kQtd3, Algorithm::kArbitraryTd3),
                         [](const auto& info) { return std::string(algorithm_name(info.param)); });

TEST(AlgorithmRunTest, ArbitraryTd3ResumesExactly) {
  const std::string base = ::testing::TempDir() + "/flatslide_algo_resume_";
  std::filesystem::remove_all(base + "a");
  std::filesystem::remove_all(base + "b");
  const AgentConfig ac = small(Algorithm::kArbitraryTd3);
  TrainerConfig whole = short_run(base + "a", 160);
  whole.checkpoint_every_steps = 0;
  InProcessTrainer uninterrupted(AppConfig{}, whole, ac, ObservationConfig{}, ReplayConfig{});
  uninterrupted.run();
  {
    InProcessTrainer part(AppConfig{}, short_run(base + "b", 80), ac, ObservationConfig{},
                          ReplayConfig{});
    part.run();
  }
  TrainerConfig rest = short_run(base + "b", 160);
  rest.resume = true;
  InProcessTrainer resumed(AppConfig{}, rest, ac, ObservationConfig{}, ReplayConfig{});
  resumed.run();
  EXPECT_EQ(resumed.learner().updates(), uninterrupted.learner().updates());
  for (const char* f : {"actor.bin", "critic1.bin", "critic2_target.bin"}) {
    EXPECT_EQ(read_all(base + "a/checkpoint/agent/" + f), read_all(base + "b/checkpoint/agent/" + f))
        << f;
  }
}

TEST(AlgorithmRunTest, TooFewSlotsForTheScenesIsAnError) {
  TrainerConfig t = short_run(::testing::TempDir() + "/flatslide_algo_slots", 10);
  t.objects = 4;
  EXPECT_THROW(InProcessTrainer(AppConfig{}, t, small(Algorithm::kPdqn), ObservationConfig{},
                                ReplayConfig{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
