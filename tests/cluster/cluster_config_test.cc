// cluster.yaml (common/cluster/cluster_config.h): the shipped file, the
// ablation switch, and errors that name file, line and key.
#include <gtest/gtest.h>

#include "flatslide/cluster_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_cluster_config(yaml, "c.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ClusterConfigTest, TheShippedFileMatchesTheDefaults) {
  const ClusterConfig c = load_cluster_config(default_cluster_config_path());
  const ClusterConfig d;
  EXPECT_EQ(c.run_dir, d.run_dir);
  EXPECT_EQ(c.algorithm1, d.algorithm1);
  EXPECT_EQ(c.transport.discovery, d.transport.discovery);
  EXPECT_EQ(c.actor.publish_every_transitions, d.actor.publish_every_transitions);
  EXPECT_EQ(c.actor.objects, d.actor.objects);
  EXPECT_EQ(c.replay.demo_episodes, d.replay.demo_episodes);
  EXPECT_EQ(c.replay.demo_file, d.replay.demo_file);
  EXPECT_EQ(c.replay.samples_per_insert, d.replay.samples_per_insert);
  EXPECT_EQ(c.learner.batch_size, d.learner.batch_size);
  EXPECT_EQ(c.learner.publish_every_updates, d.learner.publish_every_updates);
  EXPECT_EQ(c.evaluator.suites, d.evaluator.suites);
  EXPECT_EQ(c.evaluator.episodes_per_suite, d.evaluator.episodes_per_suite);
}

TEST(ClusterConfigTest, Algorithm1OffSwitchesEveryPartOff) {
  const ClusterConfig c = parse_cluster_config("algorithm1: false\n", "c.yaml");
  EXPECT_FALSE(c.actor.curriculum);
  EXPECT_FALSE(c.actor.demo_starts);
  EXPECT_FALSE(c.learner.curriculum);
  EXPECT_EQ(c.replay.demo_episodes, 0);
  const ClusterConfig on = parse_cluster_config("algorithm1: true\n", "c.yaml");
  EXPECT_TRUE(on.actor.curriculum && on.actor.demo_starts && on.learner.curriculum);
}

TEST(ClusterConfigTest, ErrorsNameFileLineAndKey) {
  EXPECT_NE(error_of("learner:\n  batch_sise: 3\n").find("c.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("learner:\n  batch_sise: 3\n").find("batch_size"), std::string::npos);
  const std::string range = error_of("replay:\n  samples_per_insert: -1\n");
  EXPECT_NE(range.find("replay.samples_per_insert"), std::string::npos) << range;
  const std::string targets = error_of("actor: {objects: 3, targets: 5}\n");
  EXPECT_NE(targets.find("targets"), std::string::npos) << targets;
  const std::string greedy = error_of("actor: {greedy_every: 0}\n");
  EXPECT_NE(greedy.find("greedy_every"), std::string::npos) << greedy;
  const std::string discovery = error_of("transport: {discovery: broadcast}\n");
  EXPECT_NE(discovery.find("transport.discovery"), std::string::npos) << discovery;
}

TEST(ClusterConfigTest, TheReplayTakesTheClusterRateLimiter) {
  ClusterConfig c;
  c.replay.samples_per_insert = 32;
  c.replay.min_size_to_sample = 500;
  ReplayConfig train;
  train.n_step = 3;
  const ReplayConfig r = cluster_replay_config(train, c);
  EXPECT_EQ(r.samples_per_insert, 32);
  EXPECT_EQ(r.min_size_to_sample, 500u);
  EXPECT_EQ(r.n_step, 3);
}

}  // namespace
}  // namespace flatslide
