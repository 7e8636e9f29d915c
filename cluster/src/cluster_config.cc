#include "flatslide/cluster_config.h"

#include <algorithm>

#include "flatslide/yaml_fields.h"

namespace flatslide {

namespace {

void read_actor(const YamlNode& node, ActorConfig& c) {
  MapReader r(node);
  r.read("publish_every_transitions", c.publish_every_transitions, 1, 4096);
  r.read("objects", c.objects, 1, kMaxObjects);
  r.read("targets", c.targets, 1, kMaxObjects);
  if (auto e = r.get("explore")) {
    MapReader x(*e);
    x.read("epsilon", c.explore.epsilon, closed(0, 1));
    x.read("delta", c.explore.delta, closed(0, 2));
    x.finish();
  }
  r.read("demo_max_back", c.demo_max_back, 1, 100);
  r.read("greedy_every", c.greedy_every, 0, 1000);
  r.read("lookahead", c.lookahead);
  r.finish();
  if (c.targets > c.objects) r.fail("targets", "must not exceed objects");
}

void read_replay(const YamlNode& node, ReplayProcessConfig& c) {
  MapReader r(node);
  int pending = static_cast<int>(c.service.pending_limit);
  r.read("pending_limit", pending, 1, 1 << 20);
  c.service.pending_limit = static_cast<std::size_t>(pending);
  r.read("demo_episodes", c.demo_episodes, 0, 100000);
  r.read("demo_file", c.demo_file);
  r.read("demo_seed", c.demo_seed);
  r.read("samples_per_insert", c.samples_per_insert, closed(0, 100000));
  r.read("tolerance", c.tolerance, closed(1, 1e9));
  int min_size = static_cast<int>(c.min_size_to_sample);
  r.read("min_size_to_sample", min_size, 1, 100000000);
  c.min_size_to_sample = min_size;
  r.finish();
}

void read_learner(const YamlNode& node, LearnerConfig& c) {
  MapReader r(node);
  r.read("batch_size", c.batch_size, 1, int(protocol::kMaxBatchTransitions));
  r.read("publish_every_updates", c.publish_every_updates, 1, 1000000);
  int every = static_cast<int>(c.checkpoint_every_updates);
  r.read("checkpoint_every_updates", every, 0, 1000000000);
  c.checkpoint_every_updates = every;
  int max = static_cast<int>(c.max_updates);
  r.read("max_updates", max, 0, 2000000000);
  c.max_updates = max;
  r.read("broadcast_every_episodes", c.broadcast_every_episodes, 1, 1000000);
  r.read("zeta_from_greedy", c.zeta_from_greedy);
  int log = static_cast<int>(c.log_every_updates);
  r.read("log_every_updates", log, 1, 1000000);
  c.log_every_updates = log;
  r.finish();
}

void read_evaluator(const YamlNode& node, EvaluatorConfig& c) {
  MapReader r(node);
  r.read("every_versions", c.every_versions, 1, 1000000);
  if (auto s = r.get("suites")) {
    c.suites.clear();
    for_each_element(*s, [&](const YamlNode& e) { c.suites.push_back(read_string(e)); });
    if (c.suites.empty()) r.fail("suites", "must name at least one suite");
  }
  r.read("suites_dir", c.suites_dir);
  r.read("episodes_per_suite", c.episodes_per_suite, 0, 100000);
  r.read("rollout", c.rollout);
  r.finish();
}

ClusterConfig read_cluster(const YamlNode& root) {
  ClusterConfig c;
  MapReader r(root);
  r.read("run_dir", c.run_dir);
  r.read("status_period", c.status_period, open_closed(0, 60));
  r.read("learner_silence", c.learner_silence, open_closed(0, 3600));
  r.read("algorithm1", c.algorithm1);
  if (auto n = r.get("transport")) transport::read_transport(*n, c.transport);
  if (auto n = r.get("actor")) read_actor(*n, c.actor);
  if (auto n = r.get("replay")) read_replay(*n, c.replay);
  if (auto n = r.get("learner")) read_learner(*n, c.learner);
  if (auto n = r.get("evaluator")) read_evaluator(*n, c.evaluator);
  r.finish();
  if (c.run_dir.empty()) r.fail("run_dir", "must not be empty");
  c.actor.curriculum = c.algorithm1;
  c.actor.demo_starts = c.algorithm1;
  c.learner.curriculum = c.algorithm1;
  if (!c.algorithm1) c.replay.demo_episodes = 0;
  if (c.algorithm1 && c.learner.zeta_from_greedy && c.actor.greedy_every == 0) {
    r.fail("actor", "greedy_every must be >= 1 while learner.zeta_from_greedy is true (zeta is "
                    "measured on greedy episodes)");
  }
  return c;
}

}  // namespace

std::string default_cluster_config_path() {
  return repository_root() + "/" + kDefaultClusterConfigPath;
}

ClusterConfig parse_cluster_config(const std::string& yaml_text, const std::string& name) {
  return read_cluster(parse_yaml(yaml_text, name));
}

ClusterConfig load_cluster_config(const std::string& path) {
  return parse_cluster_config(read_text_file(path), path);
}

ReplayConfig cluster_replay_config(const ReplayConfig& train, const ClusterConfig& cluster) {
  ReplayConfig r = train;
  r.samples_per_insert = cluster.replay.samples_per_insert;
  r.samples_per_insert_tolerance =
      std::max(cluster.replay.tolerance, std::max(1.0, r.samples_per_insert) / 2);
  r.min_size_to_sample = static_cast<std::size_t>(
      std::min<int64_t>(cluster.replay.min_size_to_sample, int64_t(r.capacity_transitions)));
  return r;
}

ClusterSettings load_cluster_settings(const std::string& app_path, const std::string& train_path,
                                      const std::string& cluster_path) {
  ClusterSettings s;
  s.app = load_app_config(app_path.empty() ? default_app_config_path() : app_path);
  s.train = load_train_settings(train_path.empty() ? default_train_settings_path() : train_path);
  s.cluster = load_cluster_config(cluster_path.empty() ? default_cluster_config_path()
                                                       : cluster_path);
  s.replay = cluster_replay_config(s.train.replay, s.cluster);
  return s;
}

std::unique_ptr<Agent> make_configured_agent(const ClusterSettings& s) {
  return make_agent(s.train.agent_config(), s.train.observation, s.app.sim.workspace, s.app.task,
                    s.app.sim.primitive);
}

DemonstrationFileInfo demonstration_file_info(const ClusterSettings& s) {
  DemonstrationFileInfo info;
  info.episodes = s.cluster.replay.demo_episodes;
  info.seed = s.cluster.replay.demo_seed != 0 ? s.cluster.replay.demo_seed : s.app.seed ^ 0xD3D0;
  info.n_step = s.replay.n_step;
  info.gamma = s.replay.gamma;
  info.settings = demonstration_settings(s.app, s.train.trainer.curriculum_config);
  return info;
}

}  // namespace flatslide
