// The distributed system's settings (deploy/config/cluster.yaml): which
// processes do what, how they find each other, where a run lives. The world
// comes from default.yaml and the networks, replay, observation and
// curriculum from train.yaml, as for the in-process trainer, so a result
// of either can be compared with the other. Reference: docs/distributed.md.
#pragma once

#include <memory>
#include <string>

#include "flatslide/actor.h"
#include "flatslide/app_config.h"
#include "flatslide/demonstrations.h"
#include "flatslide/evaluator.h"
#include "flatslide/learner.h"
#include "flatslide/replay_service.h"
#include "flatslide/train_settings.h"
#include "flatslide/transport.h"

namespace flatslide {

struct ReplayProcessConfig {
  ReplayServiceConfig service;
  int demo_episodes = 8000;              // expert demonstrations put into B_d at a fresh start
  // B_d made beforehand (tools/record_demos; demonstrations.h): at a fresh
  // start it is loaded when it matches this run, else the replay records the
  // demonstrations itself and writes the file when done. "" = no file.
  std::string demo_file = "runs/demos/b_d.replay";
  // The expert recorder's seed; 0 = app.seed ^ 0xD3D0 (each world seed its
  // own B_d). A fixed one lets runs of several seeds share one B_d file
  // (deploy/reproduce.sh: the seeds then vary the learner and the actors).
  uint64_t demo_seed = 0;
  double samples_per_insert = 192;       // train samples per inserted transition (rate limiter)
  double tolerance = 4096;               // samples, the limiter's slack
  int64_t min_size_to_sample = 1000;     // transitions in B_t before the first batch
};

struct ClusterConfig {
  std::string run_dir = "runs/cluster";  // metrics, logs, checkpoint/, replay/, evals
  double status_period = 1.0;            // s, heartbeat period of every process
  double learner_silence = 30.0;         // s without learner heartbeats before actors say so
  // Algorithm 1 on/off (the paper's Table 2 ablation): off trains on
  // actor.objects/targets from the start, without the curriculum,
  // demonstrations or demonstration-state starts.
  bool algorithm1 = true;
  transport::TransportConfig transport;
  ActorConfig actor;
  ReplayProcessConfig replay;
  LearnerConfig learner;
  EvaluatorConfig evaluator;
};

inline constexpr const char* kDefaultClusterConfigPath = "deploy/config/cluster.yaml";
std::string default_cluster_config_path();  // repository_root() + the path above

// Throws ConfigError naming file:line: key and the allowed range. The
// result is consistent: algorithm1 is applied to actor.curriculum,
// actor.demo_starts and learner.curriculum.
ClusterConfig load_cluster_config(const std::string& path);
ClusterConfig parse_cluster_config(const std::string& yaml_text, const std::string& name);
// Every field as cluster.yaml text that parses back to `config` (the
// learner writes it beside a run's checkpoint as RUN/cluster.yaml).
std::string dump_cluster_config(const ClusterConfig& config);

// The replay config the processes use: train.yaml's, with the limiter of
// `cluster` (the in-process trainer paces updates itself instead).
ReplayConfig cluster_replay_config(const ReplayConfig& train, const ClusterConfig& cluster);

// Everything one process needs, loaded from the three files.
struct ClusterSettings {
  AppConfig app;
  TrainSettings train;
  ClusterConfig cluster;
  ReplayConfig replay;  // cluster_replay_config(train.replay, cluster)
};
ClusterSettings load_cluster_settings(const std::string& app_path, const std::string& train_path,
                                      const std::string& cluster_path);

// The agent train.yaml configures (agent.algorithm and its settings, the
// observation), for the world of app: what the actor, learner and evaluator
// cores are given.
std::unique_ptr<Agent> make_configured_agent(const ClusterSettings& s);

// What the replay records into B_d at a fresh start (replay.demo_episodes
// with the recorder seed app.seed ^ 0xD3D0, n-step and discount, world and
// curriculum): replay.demo_file must match it to be used.
DemonstrationFileInfo demonstration_file_info(const ClusterSettings& s);

}  // namespace flatslide
