// The paper's method learns the one-object, one-target task. Slow (about
// 7 minutes on a 2-core machine): labelled "learning", part of the CI suite;
// alone: deploy/test.sh -R learning_test
#include <gtest/gtest.h>

#include <filesystem>

#include "flatslide/trainer.h"

namespace flatslide {
namespace {

TEST(LearningTest, OursLearnsTheOneObjectTaskWithDemonstrations) {
  TrainerConfig t;
  t.env_steps = 30000;
  t.objects = 1;
  t.targets = 1;
  t.warmup_steps = 500;
  t.batch_size = 128;
  t.updates_per_step = 1;
  t.demo_episodes = 200;
  t.demo_starts = false;
  t.wall_minutes = 0;
  t.eval_suite = "";  // the figure below was measured without them
  t.eval_every_steps = 0;
  t.eval_episodes = 50;
  t.checkpoint_every_steps = 0;
  t.progress = false;
  t.out_dir = ::testing::TempDir() + "/flatslide_learning_test";
  std::filesystem::remove_all(t.out_dir);
  PerObjectTd3Config agent;
  agent.actor.layer_norm = agent.critic.layer_norm = true;
  ReplayConfig replay;
  replay.n_step = 3;
  InProcessTrainer trainer(AppConfig{}, t, agent, ObservationConfig{}, replay);
  const EvalResult r = trainer.run();
  EXPECT_EQ(r.episodes, 50);
  EXPECT_GE(r.success_rate, 0.9);  // measured 0.94 with this seed (docs/learning.md)
}

}  // namespace
}  // namespace flatslide
