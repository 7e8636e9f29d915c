#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/trainer.h"

namespace flatslide {
namespace {

TrainerConfig short_run(const std::string& dir) {
  TrainerConfig t;
  t.wall_minutes = 0;
  t.demo_episodes = 0;
  t.eval_suite = "";
  t.env_steps = 200;
  t.objects = 2;
  t.targets = 1;
  t.warmup_steps = 50;
  t.batch_size = 16;
  t.updates_per_step = 1;
  t.eval_every_steps = 100;
  t.eval_episodes = 2;
  t.log_every_updates = 20;
  t.out_dir = dir;
  t.progress = false;
  return t;
}

int count_lines(const std::string& path, const std::string& type) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"type\":\"" + type + "\"") != std::string::npos) ++n;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
  return n;
}

TEST(InProcessTrainerTest, AShortRunTrainsAndWritesEveryKindOfMetric) {
  const std::string dir = ::testing::TempDir() + "/flatslide_trainer_test";
  std::filesystem::remove_all(dir);
  AppConfig app;
  InProcessTrainer trainer(app, short_run(dir), PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  const EvalResult r = trainer.run();
  EXPECT_EQ(r.episodes, 2);
  EXPECT_GE(r.success_rate, 0.0);
  EXPECT_LE(r.success_rate, 1.0);
  // One update per env step once B_t holds the 50 warm-up transitions; the
  // 3-step recorder emits a transition up to n_step - 1 = 2 steps after its
  // first step (at once at an episode end), so B_t reaches 50 at env step 50
  // to 52 and where episodes end moves the count by up to two (151 with the
  // mean context before coverage masks, 150 with them, 149 with the max
  // context). The run finishes its last episode (at most 14 steps past the
  // budget).
  const int64_t updates = trainer.agent().updates();
  EXPECT_GE(updates, 200 - 50 - 2);
  EXPECT_LE(updates, 200 - 50 + 1 + 14);
  const std::string metrics = dir + "/metrics.jsonl";
  EXPECT_GT(count_lines(metrics, "episode"), 0);
  EXPECT_EQ(count_lines(metrics, "update"), updates / 20);
  EXPECT_EQ(count_lines(metrics, "eval"), 3);  // after 100, after 200, and the final one
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint/trainer.txt"));
}

TEST(InProcessTrainerTest, SameSeedGivesTheSameRun) {
  auto weights_after_run = [](const std::string& dir) {
    AppConfig app;
    InProcessTrainer trainer(app, short_run(dir), PerObjectTd3Config{}, ObservationConfig{},
                             ReplayConfig{});
    trainer.run();
    std::vector<float> w;
    for (const auto& p : trainer.agent().actor().params()) w.insert(w.end(), p.data, p.data + p.size);
    return w;
  };
  const std::string base = ::testing::TempDir() + "/flatslide_trainer_seed_";
  EXPECT_EQ(weights_after_run(base + "a"), weights_after_run(base + "b"));
}

std::vector<float> actor_weights(InProcessTrainer& t) {
  std::vector<float> w;
  for (const auto& p : t.agent().actor().params()) w.insert(w.end(), p.data, p.data + p.size);
  for (const auto& p : t.agent().critic(0).params()) w.insert(w.end(), p.data, p.data + p.size);
  return w;
}

class ResumeTest : public ::testing::TestWithParam<bool> {};

TEST_P(ResumeTest, ResumedRunEndsExactlyLikeAnUninterruptedOne) {
  const std::string base = ::testing::TempDir() + "/flatslide_trainer_resume_" +
                           (GetParam() ? "curriculum_" : "");
  std::filesystem::remove_all(base + "a");
  std::filesystem::remove_all(base + "b");
  AppConfig app;
  auto short_run = [&](const std::string& dir) {
    TrainerConfig t = flatslide::short_run(dir);
    t.curriculum = GetParam();
    t.curriculum_config.window = 5;  // mu moves within the short run
    t.curriculum_config.max_objects = 4;
    return t;
  };
  TrainerConfig whole = short_run(base + "a");
  whole.checkpoint_every_steps = 0;
  InProcessTrainer uninterrupted(app, whole, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  uninterrupted.run();

  TrainerConfig first = short_run(base + "b");
  first.env_steps = 100;  // stops at the first episode end after 100 steps
  {
    InProcessTrainer part(app, first, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
    part.run();
  }  // the process "dies" here; only the checkpoint survives
  TrainerConfig rest = short_run(base + "b");
  rest.resume = true;
  InProcessTrainer resumed(app, rest, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  resumed.run();
  EXPECT_EQ(resumed.agent().updates(), uninterrupted.agent().updates());
  EXPECT_EQ(actor_weights(resumed), actor_weights(uninterrupted));
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutCurriculum, ResumeTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "curriculum" : "fixed"; });

TEST(InProcessTrainerTest, CurriculumDecidesTheObjectCounts) {
  TrainerConfig t = short_run(::testing::TempDir() + "/flatslide_trainer_curriculum");
  std::filesystem::remove_all(t.out_dir);
  t.curriculum = true;
  t.objects = 7;  // ignored: the curriculum starts at 2 objects
  InProcessTrainer trainer(AppConfig{}, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  trainer.run();
  std::ifstream in(t.out_dir + "/metrics.jsonl");
  int episodes = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"type\":\"episode\"") == std::string::npos) continue;
    ++episodes;
    EXPECT_NE(line.find("\"curriculum/mu\":2"), std::string::npos) << line;
    EXPECT_EQ(line.find("\"objects\":7"), std::string::npos) << line;
  }
  EXPECT_GT(episodes, 0);
}

// Episode lines of a run's metrics: (objects, demo_start) each.
std::vector<std::pair<int, bool>> episode_starts(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::pair<int, bool>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"type\":\"episode\"") == std::string::npos) continue;
    const size_t at = line.find("\"objects\":");
    out.emplace_back(std::stoi(line.substr(at + 10)),
                     line.find("\"demo_start\":true") != std::string::npos);
  }
  return out;
}

TEST(InProcessTrainerTest, DemoStartsWithoutCurriculumKeepTheObjectCount) {
  for (const bool on : {true, false}) {
    TrainerConfig t = short_run(::testing::TempDir() + "/flatslide_trainer_demo_starts");
    std::filesystem::remove_all(t.out_dir);
    t.objects = 3;
    t.demo_starts = on;
    InProcessTrainer trainer(AppConfig{}, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
    trainer.run();
    int demo = 0;
    const auto episodes = episode_starts(t.out_dir + "/metrics.jsonl");
    for (const auto& [objects, demo_start] : episodes) {
      EXPECT_EQ(objects, 3);
      demo += demo_start ? 1 : 0;
    }
    // p_d is eps_2 = 0.5 until a window of random starts has succeeded.
    ASSERT_GE(episodes.size(), 10u);
    if (on) {
      EXPECT_GT(demo, 0);
      EXPECT_LT(demo, int(episodes.size()));
    } else {
      EXPECT_EQ(demo, 0);
    }
  }
}

// The best periodic evaluation's weights are kept in <out>/best: loaded into
// a fresh trainer's agent, they score what they scored when chosen, and that
// is the highest score of the run's evaluations.
TEST(InProcessTrainerTest, KeepsTheWeightsOfTheBestEvaluation) {
  const std::string dir = ::testing::TempDir() + "/flatslide_trainer_best";
  std::filesystem::remove_all(dir);
  // An earlier run's best in the folder: a fresh run must not keep it.
  std::filesystem::create_directories(dir + "/best");
  std::ofstream(dir + "/best/eval.txt") << "env_steps 7\nsuccess_rate 1.5\n";
  TrainerConfig t = short_run(dir);
  t.env_steps = 300;
  t.eval_every_steps = 50;
  t.eval_episodes = 4;
  AppConfig app;
  InProcessTrainer trainer(app, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  trainer.run();
  const BestResult best = trainer.best();
  ASSERT_GE(best.env_steps, 50);
  EXPECT_FALSE(best.suite.has_value());  // no eval_suite
  double highest = -1;
  std::ifstream in(dir + "/metrics.jsonl");
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("\"success_rate\":");
    if (line.find("\"type\":\"eval\"") == std::string::npos || at == std::string::npos) continue;
    highest = std::max(highest, std::stod(line.substr(at + 15)));
  }
  EXPECT_DOUBLE_EQ(best.eval_success_rate, highest);
  std::ifstream file(dir + "/best/eval.txt");
  std::string key;
  int64_t steps = 0;
  ASSERT_TRUE(file >> key >> steps);
  EXPECT_EQ(steps, best.env_steps);

  TrainerConfig other = short_run(dir + "_reload");
  InProcessTrainer reloaded(app, other, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  reloaded.learner().load(dir + "/best/agent");
  const EvalResult again = reloaded.evaluate(t.eval_episodes, t.objects, t.targets, app.seed);
  EXPECT_DOUBLE_EQ(again.success_rate, best.eval_success_rate);
}

// A checkpoint whose train buffer is cut short (and no previous generation):
// the resume fails naming the file, and the trainer keeps its own networks
// (the agent files, read before the buffer, are not half taken).
TEST(InProcessTrainerTest, AFailedResumeLeavesTheTrainerAsItWas) {
  TrainerConfig t = short_run(::testing::TempDir() + "/flatslide_trainer_atomic");
  std::filesystem::remove_all(t.out_dir);
  t.env_steps = 100;
  {
    InProcessTrainer part(AppConfig{}, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
    part.run();
  }
  const std::filesystem::path ckpt = std::filesystem::path(t.out_dir) / "checkpoint";
  std::filesystem::remove_all(t.out_dir + "/checkpoint.old");
  std::filesystem::resize_file(ckpt / "train.replay",
                               std::filesystem::file_size(ckpt / "train.replay") / 2);
  t.resume = true;
  InProcessTrainer resumed(AppConfig{}, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  const std::vector<float> before = actor_weights(resumed);
  try {
    resumed.run();
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("replay"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(actor_weights(resumed) == before) << "the networks changed";
  EXPECT_EQ(resumed.agent().updates(), 0);
}

TEST(InProcessTrainerTest, ResumingWithoutACheckpointSaysSo) {
  TrainerConfig t = short_run(::testing::TempDir() + "/flatslide_trainer_none");
  std::filesystem::remove_all(t.out_dir);
  t.resume = true;
  InProcessTrainer trainer(AppConfig{}, t, PerObjectTd3Config{}, ObservationConfig{}, ReplayConfig{});
  try {
    trainer.run();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trainer.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flatslide
