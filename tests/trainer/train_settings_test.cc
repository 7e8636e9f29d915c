#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "flatslide/app_config.h"
#include "flatslide/train_settings.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_train_settings(text, "t.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TrainSettingsTest, DefaultFileHoldsExactlyTheDefaults) {
  const TrainSettings from_file = load_train_settings(default_train_settings_path());
  EXPECT_EQ(dump_train_settings(from_file), dump_train_settings(TrainSettings{}));
}

// deploy/config/paper/: the paper's task and method as written, our
// defaults elsewhere (the keys it leaves out).
TEST(PaperProfileTest, TakesOutWhatWeAddedAndKeepsTheRest) {
  const std::filesystem::path dir =
      std::filesystem::path(default_train_settings_path()).parent_path() / "paper";
  const AppConfig world = load_app_config((dir / "default.yaml").string());
  EXPECT_FALSE(world.sim.primitive.keep_on_table);
  EXPECT_FALSE(world.sim.primitive.guard_shoved);
  EXPECT_EQ(world.sim.primitive.d_min, 0.0);
  EXPECT_EQ(world.reward.extra_reading, ExtraReading::kTowardT1);
  EXPECT_EQ(world.reward.fall_penalty, 0.0);
  EXPECT_EQ(world.reward.shaping_weight, 0.0);
  EXPECT_TRUE(world.reward.sparse && world.reward.extra);
  const AppConfig ours;
  EXPECT_EQ(world.task.max_steps, ours.task.max_steps);
  EXPECT_EQ(world.sim.physics.timestep, ours.sim.physics.timestep);
  EXPECT_EQ(world.sim.primitive.d_max, ours.sim.primitive.d_max);

  const TrainSettings paper = load_train_settings((dir / "train.yaml").string());
  const PerObjectTd3Config& a = paper.agent;
  EXPECT_EQ(a.bc_weight, 0.0);
  EXPECT_FALSE(a.bc_demo_unfiltered);
  EXPECT_EQ(a.margin_weight, 0.0);
  EXPECT_FALSE(a.critic_displacement);
  EXPECT_EQ(a.veto_drag_m, 0.0);
  EXPECT_FALSE(a.veto_graspable);
  EXPECT_EQ(a.lookahead, 0);
  EXPECT_TRUE(a.search_d.empty() && a.search_theta.empty());
  const TrainSettings defaults;
  EXPECT_EQ(paper.replay.gamma, defaults.replay.gamma);
  EXPECT_EQ(paper.replay.n_step, defaults.replay.n_step);
  EXPECT_EQ(paper.agent.actor_lr, defaults.agent.actor_lr);
  EXPECT_EQ(paper.trainer.curriculum_config.max_objects, defaults.trainer.curriculum_config.max_objects);
}

TEST(TrainSettingsTest, DumpThenParseRoundTrips) {
  TrainSettings s;
  s.trainer.env_steps = 123;
  s.trainer.explore_end = {0.01, 0.02};
  s.trainer.eval_suite = "deploy/suites/r3.yaml";
  s.agent.critic.encoder = {64, 32};
  s.agent.actor.layer_norm = s.agent.critic.layer_norm = true;
  s.agent.actor.context_max = s.agent.critic.context_max = true;
  s.agent.critic_lr = 1e-4;
  s.agent.search_d = {0.05, 0.125};
  s.agent.search_theta = {0.3};
  s.agent.critic_displacement = true;
  s.agent.lookahead_depth = 2;
  s.agent.lookahead_rollout = 5;
  s.agent.lookahead_refine_d = {0.1, 0.2};
  s.agent.lookahead_refine_theta = {};
  s.agent.lookahead_refine_rounds = 3;
  s.agent.lookahead_refine_top = 2;
  s.agent.lookahead_cut = false;
  s.agent.veto_drag_m = 0.004;
  s.agent.veto_graspable = true;
  s.agent.margin_weight = 0.7;
  s.agent.margin = 0.25;
  s.agent.bc_demo_unfiltered = true;
  s.replay.n_step = 3;
  s.observation.ego_channels = {true, false, true, false, true};
  s.observation.ego_coverage = true;
  s.trainer.curriculum = true;
  s.trainer.curriculum_config.targets = TargetRule::kPaper;
  s.trainer.curriculum_config.window = 7;
  s.algorithm = Algorithm::kMpdqn;
  s.baseline.max_objects = 4;
  s.baseline.critic_hidden = {64};
  const std::string text = dump_train_settings(s);
  EXPECT_EQ(dump_train_settings(parse_train_settings(text, "dump.yaml")), text);
}

TEST(TrainSettingsTest, AlgorithmIsReadByName) {
  const TrainSettings s =
      parse_train_settings("agent:\n  algorithm: arbitrary_td3\n  max_objects: 3\n", "a.yaml");
  EXPECT_EQ(s.algorithm, Algorithm::kArbitraryTd3);
  EXPECT_EQ(s.agent_config().baseline.max_objects, 3);
  EXPECT_NE(error_of("agent:\n  algorithm: dqn\n").find("algorithm"), std::string::npos);
}

TEST(TrainSettingsTest, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of("trainer:\n  env_step: 5\n");
  EXPECT_NE(e.find("t.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("trainer.env_step"), std::string::npos) << e;
  EXPECT_NE(e.find("env_steps"), std::string::npos) << e;  // the suggestion
}

TEST(TrainSettingsTest, ValueOutOfRangeNamesTheRange) {
  const std::string e = error_of("agent:\n  tau: 2\n");
  EXPECT_NE(e.find("t.yaml:2: agent.tau: 2 is out of range [0"), std::string::npos) << e;
}

TEST(TrainSettingsTest, SearchOffsetsMustBePositive) {
  const std::string e = error_of("agent:\n  search_d: [0.1, 0]\n");
  EXPECT_NE(e.find("t.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("agent.search_d"), std::string::npos) << e;
}

TEST(TrainSettingsTest, VetoDragIsMetresUpToTenCentimetres) {
  EXPECT_EQ(parse_train_settings("agent:\n  veto_drag_m: 0.005\n", "v.yaml").agent.veto_drag_m,
            0.005);
  const std::string e = error_of("agent:\n  veto_drag_m: 5\n");
  EXPECT_NE(e.find("t.yaml:2: agent.veto_drag_m: 5 is out of range"), std::string::npos) << e;
}

TEST(TrainSettingsTest, MoreTargetsThanObjectsIsRejected) {
  const std::string e = error_of("trainer:\n  objects: 2\n  targets: 3\n");
  EXPECT_NE(e.find("trainer.targets"), std::string::npos) << e;
}

TEST(TrainSettingsTest, EgoChannelsNeedFiveFlags) {
  const std::string e = error_of("observation:\n  ego_channels: [true]\n");
  EXPECT_NE(e.find("observation.ego_channels"), std::string::npos) << e;
}

TEST(TrainSettingsTest, InconsistentCurriculumIsNamed) {
  const std::string e = error_of("curriculum:\n  beta_low: 0.9\n");
  EXPECT_NE(e.find("t.yaml:1: curriculum: need 0 <= beta_low <= beta_high"), std::string::npos)
      << e;
}

TEST(TrainSettingsTest, CheckpointSettingsAreTheExplicitFileElseTheRunsElseNone) {
  const std::filesystem::path run =
      std::filesystem::temp_directory_path() / ("flatslide_ckpt_settings_" + std::to_string(::getpid()));
  std::filesystem::remove_all(run);
  std::filesystem::create_directories(run / "checkpoint");
  const std::string checkpoint = (run / "checkpoint").string();
  EXPECT_EQ(checkpoint_train_settings_path(checkpoint, ""), "");  // nothing beside it: defaults
  std::ofstream(run / "train.yaml") << dump_train_settings(TrainSettings{});
  const std::string beside = (run / "train.yaml").string();
  EXPECT_EQ(checkpoint_train_settings_path(checkpoint, ""), beside);
  EXPECT_EQ(checkpoint_train_settings_path(checkpoint + "/", ""), beside);
  EXPECT_EQ(checkpoint_train_settings_path(checkpoint, "other.yaml"), "other.yaml");
  std::filesystem::remove_all(run);
}

}  // namespace
}  // namespace flatslide
