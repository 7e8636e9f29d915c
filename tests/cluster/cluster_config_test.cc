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

// Every field off its default, so a field the dump leaves out parses back
// as the default and fails the comparison below.
ClusterConfig perturbed() {
  ClusterConfig c;
  c.run_dir = "runs/a \"b\"";
  c.status_period = 0.5;
  c.learner_silence = 12.25;
  c.algorithm1 = false;
  c.transport.domain_id = 17;
  c.transport.discovery = "peers";
  c.transport.peers = {"10.0.0.2", "10.0.0.3"};
  c.transport.listen_address = "10.0.0.1";
  c.transport.profiles_file = "/tmp/profiles.xml";
  c.transport.shared_memory = true;  // not the default
  c.transport.topic_prefix = "t1";
  c.transport.type_object = false;
  c.transport.security = "encrypt";
  c.transport.security_dir = "/tmp/pki";
  c.actor = {0, 16, false, 6, 2, {0.2, 0.3}, false, 5, 3};
  c.replay.service.pending_limit = 100;
  c.replay.demo_episodes = 0;  // algorithm1 off forces 0
  c.replay.demo_file = "";
  c.replay.demo_seed = 4242;
  c.replay.samples_per_insert = 64.5;
  c.replay.tolerance = 999;
  c.replay.min_size_to_sample = 77;
  c.learner = {0, 64, 10, 100, 2000, false, false, 3, 40};
  c.evaluator = {7, {"r3", "c9"}, "/tmp/suites", 5, true};
  return c;
}

TEST(ClusterConfigTest, DumpParsesBackToEveryField) {
  const ClusterConfig a = perturbed();
  const ClusterConfig b = parse_cluster_config(dump_cluster_config(a), "dump.yaml");
  EXPECT_EQ(b.run_dir, a.run_dir);
  EXPECT_EQ(b.status_period, a.status_period);
  EXPECT_EQ(b.learner_silence, a.learner_silence);
  EXPECT_EQ(b.algorithm1, a.algorithm1);
  EXPECT_EQ(b.transport.domain_id, a.transport.domain_id);
  EXPECT_EQ(b.transport.discovery, a.transport.discovery);
  EXPECT_EQ(b.transport.peers, a.transport.peers);
  EXPECT_EQ(b.transport.listen_address, a.transport.listen_address);
  EXPECT_EQ(b.transport.profiles_file, a.transport.profiles_file);
  EXPECT_EQ(b.transport.shared_memory, a.transport.shared_memory);
  EXPECT_EQ(b.transport.type_object, a.transport.type_object);
  EXPECT_EQ(b.transport.topic_prefix, a.transport.topic_prefix);
  EXPECT_EQ(b.transport.security, a.transport.security);
  EXPECT_EQ(b.transport.security_dir, a.transport.security_dir);
  EXPECT_EQ(b.actor.publish_every_transitions, a.actor.publish_every_transitions);
  EXPECT_EQ(b.actor.objects, a.actor.objects);
  EXPECT_EQ(b.actor.targets, a.actor.targets);
  EXPECT_EQ(b.actor.explore.epsilon, a.actor.explore.epsilon);
  EXPECT_EQ(b.actor.explore.delta, a.actor.explore.delta);
  EXPECT_EQ(b.actor.demo_max_back, a.actor.demo_max_back);
  EXPECT_EQ(b.actor.greedy_every, a.actor.greedy_every);
  EXPECT_EQ(b.replay.service.pending_limit, a.replay.service.pending_limit);
  EXPECT_EQ(b.replay.demo_episodes, a.replay.demo_episodes);
  EXPECT_EQ(b.replay.demo_file, a.replay.demo_file);
  EXPECT_EQ(b.replay.demo_seed, a.replay.demo_seed);
  EXPECT_EQ(b.replay.samples_per_insert, a.replay.samples_per_insert);
  EXPECT_EQ(b.replay.tolerance, a.replay.tolerance);
  EXPECT_EQ(b.replay.min_size_to_sample, a.replay.min_size_to_sample);
  EXPECT_EQ(b.learner.batch_size, a.learner.batch_size);
  EXPECT_EQ(b.learner.publish_every_updates, a.learner.publish_every_updates);
  EXPECT_EQ(b.learner.checkpoint_every_updates, a.learner.checkpoint_every_updates);
  EXPECT_EQ(b.learner.max_updates, a.learner.max_updates);
  EXPECT_EQ(b.learner.broadcast_every_episodes, a.learner.broadcast_every_episodes);
  EXPECT_EQ(b.learner.zeta_from_greedy, a.learner.zeta_from_greedy);
  EXPECT_EQ(b.learner.log_every_updates, a.learner.log_every_updates);
  EXPECT_EQ(b.evaluator.every_versions, a.evaluator.every_versions);
  EXPECT_EQ(b.evaluator.suites, a.evaluator.suites);
  EXPECT_EQ(b.evaluator.suites_dir, a.evaluator.suites_dir);
  EXPECT_EQ(b.evaluator.episodes_per_suite, a.evaluator.episodes_per_suite);
  EXPECT_EQ(b.evaluator.rollout, a.evaluator.rollout);
  EXPECT_EQ(dump_cluster_config(b), dump_cluster_config(a));
}

// Every value of deploy/config/cluster.yaml equals the struct's default.
TEST(ClusterConfigTest, TheShippedFileDumpsAsTheDefaults) {
  EXPECT_EQ(dump_cluster_config(load_cluster_config(default_cluster_config_path())),
            dump_cluster_config(ClusterConfig{}));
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

// B_d's recorder seed: the world seed's own unless replay.demo_seed fixes it
// (then runs of several world seeds share one demonstration file).
TEST(ClusterConfigTest, DemoSeedFixesTheRecorderSeedAcrossWorldSeeds) {
  ClusterSettings s;
  s.app.seed = 5;
  EXPECT_EQ(demonstration_file_info(s).seed, 5u ^ 0xD3D0u);
  s.cluster.replay.demo_seed = 77;
  EXPECT_EQ(demonstration_file_info(s).seed, 77u);
  s.app.seed = 6;
  EXPECT_EQ(demonstration_file_info(s).seed, 77u);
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
