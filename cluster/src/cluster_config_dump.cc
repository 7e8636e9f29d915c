// dump_cluster_config: the resolved cluster settings as cluster.yaml text.
#include <sstream>

#include "flatslide/cluster_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string list(const std::vector<std::string>& items, bool quote) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i ? ", " : "") + (quote ? quoted(items[i]) : items[i]);
  }
  return out + "]";
}

const char* yes(bool b) { return b ? "true" : "false"; }

void dump_transport(std::ostream& o, const transport::TransportConfig& t) {
  o << "transport:\n  domain_id: " << t.domain_id << "\n  discovery: " << t.discovery
    << "\n  peers: " << list(t.peers, false);
  if (!t.listen_address.empty()) o << "\n  listen_address: " << t.listen_address;
  if (!t.server.empty()) o << "\n  server: " << quoted(t.server);
  if (!t.profiles_file.empty()) o << "\n  profiles_file: " << quoted(t.profiles_file);
  o << "\n  shared_memory: " << yes(t.shared_memory) << "\n  topic_prefix: " << quoted(t.topic_prefix)
    << "\n  type_object: " << yes(t.type_object) << "\n  security: " << t.security;
  if (!t.security_dir.empty()) o << "\n  security_dir: " << quoted(t.security_dir);
  o << "\n";
}

void dump_processes(std::ostream& o, const ClusterConfig& c) {
  const auto d = [](double v) { return format_double(v); };
  const ActorConfig& a = c.actor;
  o << "actor:\n  publish_every_transitions: " << a.publish_every_transitions
    << "\n  objects: " << a.objects << "\n  targets: " << a.targets << "\n  explore: {epsilon: "
    << d(a.explore.epsilon) << ", delta: " << d(a.explore.delta) << "}\n  demo_max_back: "
    << a.demo_max_back << "\n  greedy_every: " << a.greedy_every
    << "\n  lookahead: " << (a.lookahead ? "true" : "false") << "\n";
  const ReplayProcessConfig& r = c.replay;
  o << "replay:\n  pending_limit: " << r.service.pending_limit << "\n  demo_episodes: "
    << r.demo_episodes << "\n  demo_file: " << quoted(r.demo_file) << "\n  demo_seed: " << r.demo_seed
    << "\n  samples_per_insert: "
    << d(r.samples_per_insert) << "\n  tolerance: " << d(r.tolerance)
    << "\n  min_size_to_sample: " << r.min_size_to_sample << "\n";
  const LearnerConfig& l = c.learner;
  o << "learner:\n  batch_size: " << l.batch_size << "\n  publish_every_updates: "
    << l.publish_every_updates << "\n  checkpoint_every_updates: " << l.checkpoint_every_updates
    << "\n  max_updates: " << l.max_updates << "\n  broadcast_every_episodes: "
    << l.broadcast_every_episodes << "\n  zeta_from_greedy: " << yes(l.zeta_from_greedy)
    << "\n  log_every_updates: " << l.log_every_updates << "\n";
  const EvaluatorConfig& e = c.evaluator;
  o << "evaluator:\n  every_versions: " << e.every_versions << "\n  suites: " << list(e.suites, true)
    << "\n  suites_dir: " << quoted(e.suites_dir) << "\n  episodes_per_suite: "
    << e.episodes_per_suite << "\n  rollout: " << yes(e.rollout) << "\n";
}

}  // namespace

std::string dump_cluster_config(const ClusterConfig& c) {
  std::ostringstream o;
  o << "run_dir: " << quoted(c.run_dir) << "\nstatus_period: " << format_double(c.status_period)
    << "\nlearner_silence: " << format_double(c.learner_silence)
    << "\nalgorithm1: " << yes(c.algorithm1) << "\n";
  dump_transport(o, c.transport);
  dump_processes(o, c);
  return o.str();
}

}  // namespace flatslide
