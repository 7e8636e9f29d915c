#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "flatslide/trainer.h"

namespace flatslide {
namespace {

TrainerConfig short_run(const std::string& dir) {
  TrainerConfig t;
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
  InProcessTrainer trainer(app, short_run(dir), OursConfig{}, ObservationConfig{}, ReplayConfig{});
  const EvalResult r = trainer.run();
  EXPECT_EQ(r.episodes, 2);
  EXPECT_GE(r.success_rate, 0.0);
  EXPECT_LE(r.success_rate, 1.0);
  EXPECT_EQ(trainer.agent().updates(), 200 - 50 + 1);  // from the 50th transition on
  const std::string metrics = dir + "/metrics.jsonl";
  EXPECT_GT(count_lines(metrics, "episode"), 0);
  EXPECT_EQ(count_lines(metrics, "update"), 7);  // every 20 of 151 updates
  EXPECT_EQ(count_lines(metrics, "eval"), 3);    // at 100, 200 and the final one
}

TEST(InProcessTrainerTest, SameSeedGivesTheSameRun) {
  auto weights_after_run = [](const std::string& dir) {
    AppConfig app;
    InProcessTrainer trainer(app, short_run(dir), OursConfig{}, ObservationConfig{},
                             ReplayConfig{});
    trainer.run();
    std::vector<float> w;
    for (const auto& p : trainer.agent().actor().params()) w.insert(w.end(), p.data, p.data + p.size);
    return w;
  };
  const std::string base = ::testing::TempDir() + "/flatslide_trainer_seed_";
  EXPECT_EQ(weights_after_run(base + "a"), weights_after_run(base + "b"));
}

}  // namespace
}  // namespace flatslide
