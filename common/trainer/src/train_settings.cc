#include "flatslide/train_settings.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "flatslide/app_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {

namespace {

void read_int64(MapReader& r, std::string_view key, int64_t& field, int64_t lo, int64_t hi) {
  if (auto n = r.get(key)) field = read_int(*n, lo, hi);
}

void read_size(MapReader& r, std::string_view key, std::size_t& field, int64_t lo, int64_t hi) {
  if (auto n = r.get(key)) field = static_cast<std::size_t>(read_int(*n, lo, hi));
}

void read_exploration(MapReader& r, std::string_view key, Exploration& e) {
  auto n = r.get(key);
  if (!n) return;
  MapReader m(*n);
  m.read("epsilon", e.epsilon, closed(0, 1));
  m.read("delta", e.delta, closed(0, 2));
  m.finish();
}

void read_widths(MapReader& r, std::string_view key, std::vector<int>& widths) {
  auto n = r.get(key);
  if (!n) return;
  widths.clear();
  for_each_element(*n, [&](const YamlNode& e) { widths.push_back(int(read_int(e, 1, 4096))); });
  if (widths.empty()) n->fail("at least one width is required");
}

// Act-time search offsets (PerObjectTd3Config::search_d), action units in (0, 2].
void read_offsets(MapReader& r, std::string_view key, std::vector<double>& offsets) {
  auto n = r.get(key);
  if (!n) return;
  offsets.clear();
  for_each_element(*n, [&](const YamlNode& e) {
    offsets.push_back(read_double(e, open_closed(0, 2)));
  });
}

void read_trainer(const YamlNode& node, TrainerConfig& t) {
  MapReader r(node);
  read_int64(r, "env_steps", t.env_steps, 1, int64_t{1} << 40);
  r.read("wall_minutes", t.wall_minutes, closed(0, 1e6));
  r.read("objects", t.objects, 1, 32);
  r.read("targets", t.targets, 1, 32);
  read_int64(r, "warmup_steps", t.warmup_steps, 1, int64_t{1} << 40);
  r.read("batch_size", t.batch_size, 1, 65536);
  r.read("updates_per_step", t.updates_per_step, closed(0, 100));
  read_exploration(r, "explore_start", t.explore_start);
  read_exploration(r, "explore_end", t.explore_end);
  read_int64(r, "explore_decay_steps", t.explore_decay_steps, 1, int64_t{1} << 40);
  read_int64(r, "eval_every_steps", t.eval_every_steps, 0, int64_t{1} << 40);
  r.read("eval_episodes", t.eval_episodes, 0, 100000);
  read_int64(r, "log_every_updates", t.log_every_updates, 0, int64_t{1} << 40);
  r.read("out_dir", t.out_dir);
  r.read("progress", t.progress);
  r.read("demo_episodes", t.demo_episodes, 0, 1000000);
  r.read("eval_suite", t.eval_suite);
  read_int64(r, "checkpoint_every_steps", t.checkpoint_every_steps, 0, int64_t{1} << 40);
  r.read("curriculum", t.curriculum);
  r.read("demo_starts", t.demo_starts);
  r.finish();
  if (t.targets > t.objects) {
    YamlNode at = find_path(node, "targets");
    at.key = node.child_key("targets");
    at.fail("more targets (" + std::to_string(t.targets) + ") than objects (" +
            std::to_string(t.objects) + ")");
  }
}

void read_curriculum(const YamlNode& node, CurriculumConfig& c) {
  MapReader r(node);
  r.read("min_objects", c.min_objects, 2, 32);
  r.read("max_objects", c.max_objects, 2, 32);
  r.read("sigma_alpha", c.sigma_alpha, open_closed(0, 10));
  r.read("window", c.window, 1, 1000000);
  r.read("beta_high", c.beta_high, closed(0, 1));
  r.read("beta_low", c.beta_low, closed(0, 1));
  if (auto n = r.get("targets")) {
    c.targets = read_name(*n, {"third", "paper"}) == 0 ? TargetRule::kThird : TargetRule::kPaper;
  }
  r.read("demo_alpha", c.demo_alpha, open_closed(0, 1));
  r.read("demo_eps_1", c.demo_eps_1, closed(0, 1));
  r.read("demo_eps_2", c.demo_eps_2, closed(0, 1));
  read_int64(r, "demo_episodes_limit", c.demo_episodes_limit, 0, int64_t{1} << 40);
  r.read("epsilon_start", c.epsilon_start, closed(0, 1));
  r.read("delta_start", c.delta_start, closed(0, 2));
  r.read("xi", c.xi, open_closed(0, 1));
  r.read("epsilon_floor", c.epsilon_floor, closed(0, 1));
  r.read("delta_floor", c.delta_floor, closed(0, 2));
  r.finish();
  if (const std::string e = validate(c); !e.empty()) node.fail(e);
}

void read_agent(const YamlNode& node, TrainSettings& s) {
  PerObjectTd3Config& a = s.agent;
  MapReader r(node);
  if (auto n = r.get("algorithm")) {
    s.algorithm = static_cast<Algorithm>(
        read_name(*n, {"ours", "pdqn", "mpdqn", "qtd3", "arbitrary_td3"}));
  }
  r.read("max_objects", s.baseline.max_objects, 1, kMaxObjects);
  read_widths(r, "baseline_actor_hidden", s.baseline.actor_hidden);
  read_widths(r, "baseline_critic_hidden", s.baseline.critic_hidden);
  read_widths(r, "actor_encoder", a.actor.encoder);
  read_widths(r, "actor_head", a.actor.head);
  read_widths(r, "critic_encoder", a.critic.encoder);
  read_widths(r, "critic_head", a.critic.head);
  bool layer_norm = a.actor.layer_norm;
  r.read("layer_norm", layer_norm);
  a.actor.layer_norm = a.critic.layer_norm = layer_norm;
  bool context_max = a.actor.context_max;
  r.read("context_max", context_max);
  a.actor.context_max = a.critic.context_max = context_max;
  r.read("preact_penalty", a.preact_penalty, closed(0, 10));
  r.read("bc_weight", a.bc_weight, closed(0, 100));
  r.read("actor_lr", a.actor_lr, open_closed(0, 1));
  r.read("critic_lr", a.critic_lr, open_closed(0, 1));
  r.read("tau", a.tau, closed(0, 1));
  r.read("policy_delay", a.policy_delay, 1, 1000);
  r.read("target_noise", a.target_noise, closed(0, 2));
  r.read("target_noise_clip", a.target_noise_clip, closed(0, 2));
  r.read("grad_clip", a.grad_clip, open_closed(0, 1e9));
  r.read("seed", a.seed);
  read_offsets(r, "search_d", a.search_d);
  read_offsets(r, "search_theta", a.search_theta);
  r.read("critic_displacement", a.critic_displacement);
  r.read("veto_drag_m", a.veto_drag_m, closed(0, 0.1));
  r.read("veto_graspable", a.veto_graspable);
  r.read("lookahead", a.lookahead, 0, 64);
  r.read("lookahead_value", a.lookahead_value);
  r.read("lookahead_depth", a.lookahead_depth, 1, 4);
  r.read("lookahead_rollout", a.lookahead_rollout, 0, 64);
  r.read("lookahead_actions", a.lookahead_actions);
  r.read("lookahead_actions_slack", a.lookahead_actions_slack, closed(0, 15));
  r.read("lookahead_expert", a.lookahead_expert);
  read_offsets(r, "lookahead_refine_d", a.lookahead_refine_d);
  read_offsets(r, "lookahead_refine_theta", a.lookahead_refine_theta);
  r.read("lookahead_refine_rounds", a.lookahead_refine_rounds, 1, 16);
  r.read("lookahead_refine_top", a.lookahead_refine_top, 1, 64);
  r.read("lookahead_cut", a.lookahead_cut);
  r.read("margin_weight", a.margin_weight, closed(0, 100));
  r.read("margin", a.margin, closed(0, 100));
  r.read("bc_demo_unfiltered", a.bc_demo_unfiltered);
  r.finish();
}

void read_replay(const YamlNode& node, ReplayConfig& c) {
  MapReader r(node);
  read_size(r, "capacity_transitions", c.capacity_transitions, 1, int64_t{1} << 32);
  read_size(r, "capacity_bytes", c.capacity_bytes, 1 << 20, int64_t{1} << 40);
  r.read("demo_fraction", c.demo_fraction, closed(0, 1));
  r.read("n_step", c.n_step, 1, 100);
  r.read("gamma", c.gamma, closed(0, 1));
  r.finish();
}

void read_observation(const YamlNode& node, ObservationConfig& o) {
  MapReader r(node);
  r.read("ego_size", o.ego_size, 0, 128);
  r.read("ego_window", o.ego_window, open_closed(0, 2));
  r.read("ego_coverage", o.ego_coverage);
  if (auto n = r.get("ego_channels")) {
    o.ego_channels.clear();
    for_each_element(*n, [&](const YamlNode& e) { o.ego_channels.push_back(read_bool(e)); });
    if (o.ego_channels.size() != 5) {
      n->fail("needs 5 flags: self, others, targets, table, outside");
    }
  }
  r.finish();
}

template <class T>
void section(MapReader& r, std::string_view key, void (*read)(const YamlNode&, T&), T& out) {
  if (auto n = r.get(key)) read(*n, out);
}

// "[a, b, ...]" of a list, each element written by `text`.
template <class T, class Text>
std::string list_text(const std::vector<T>& v, Text text) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
  return s + "]";
}

std::string widths(const std::vector<int>& w) {
  return list_text(w, [](int x) { return std::to_string(x); });
}

std::string offsets_text(const std::vector<double>& offsets) {
  return list_text(offsets, [](double x) { return format_double(x); });
}

std::string flags(const std::vector<bool>& f) {
  std::string s = "[";
  for (size_t i = 0; i < f.size(); ++i) s += std::string(i ? ", " : "") + (f[i] ? "true" : "false");
  return s + "]";
}

}  // namespace

std::string default_train_settings_path() {
  return repository_root() + "/" + kDefaultTrainSettingsPath;
}

TrainSettings parse_train_settings(const std::string& yaml_text, const std::string& name) {
  const YamlNode root = parse_yaml(yaml_text, name);
  TrainSettings s;
  if (!root.node || root.node.IsNull()) return s;
  MapReader r(root);
  section(r, "trainer", read_trainer, s.trainer);
  section(r, "agent", read_agent, s);
  section(r, "replay", read_replay, s.replay);
  section(r, "observation", read_observation, s.observation);
  section(r, "curriculum", read_curriculum, s.trainer.curriculum_config);
  r.finish();
  s.agent.lookahead_discount = s.replay.gamma;  // the look-ahead scores on the critic's scale
  return s;
}

TrainSettings load_train_settings(const std::string& path) {
  return parse_train_settings(read_text_file(path), path);
}

std::string checkpoint_train_settings_path(const std::string& checkpoint_dir,
                                           const std::string& explicit_path) {
  if (!explicit_path.empty()) return explicit_path;
  std::filesystem::path dir(checkpoint_dir);
  if (!dir.has_filename()) dir = dir.parent_path();  // "RUN/checkpoint/"
  const std::filesystem::path beside = dir.parent_path() / "train.yaml";
  return std::filesystem::exists(beside) ? beside.string() : "";
}

TrainSettings load_checkpoint_train_settings(const std::string& checkpoint_dir,
                                             const std::string& explicit_path, const char* tool) {
  const std::string path = checkpoint_train_settings_path(checkpoint_dir, explicit_path);
  std::fprintf(stderr, "%s: agent settings from %s\n", tool,
               path.empty() ? "the defaults" : path.c_str());
  return path.empty() ? TrainSettings{} : load_train_settings(path);
}

std::string dump_train_settings(const TrainSettings& s) {
  std::ostringstream o;
  const TrainerConfig& t = s.trainer;
  const PerObjectTd3Config& a = s.agent;
  const ReplayConfig& r = s.replay;
  const auto d = [](double v) { return format_double(v); };
  o << "trainer:\n  env_steps: " << t.env_steps << "\n  wall_minutes: " << d(t.wall_minutes)
    << "\n  objects: " << t.objects
    << "\n  targets: " << t.targets << "\n  warmup_steps: " << t.warmup_steps
    << "\n  batch_size: " << t.batch_size << "\n  updates_per_step: " << d(t.updates_per_step)
    << "\n  explore_start: {epsilon: " << d(t.explore_start.epsilon)
    << ", delta: " << d(t.explore_start.delta) << "}\n  explore_end: {epsilon: "
    << d(t.explore_end.epsilon) << ", delta: " << d(t.explore_end.delta)
    << "}\n  explore_decay_steps: " << t.explore_decay_steps
    << "\n  eval_every_steps: " << t.eval_every_steps << "\n  eval_episodes: " << t.eval_episodes
    << "\n  log_every_updates: " << t.log_every_updates << "\n  out_dir: \"" << t.out_dir
    << "\"\n  progress: " << (t.progress ? "true" : "false")
    << "\n  demo_episodes: " << t.demo_episodes << "\n  eval_suite: \"" << t.eval_suite
    << "\"\n  checkpoint_every_steps: " << t.checkpoint_every_steps
    << "\n  curriculum: " << (t.curriculum ? "true" : "false")
    << "\n  demo_starts: " << (t.demo_starts ? "true" : "false") << "\n";
  const CurriculumConfig& c = t.curriculum_config;
  o << "curriculum:\n  min_objects: " << c.min_objects << "\n  max_objects: " << c.max_objects
    << "\n  sigma_alpha: " << d(c.sigma_alpha) << "\n  window: " << c.window
    << "\n  beta_high: " << d(c.beta_high) << "\n  beta_low: " << d(c.beta_low)
    << "\n  targets: " << (c.targets == TargetRule::kThird ? "third" : "paper")
    << "\n  demo_alpha: " << d(c.demo_alpha) << "\n  demo_eps_1: " << d(c.demo_eps_1)
    << "\n  demo_eps_2: " << d(c.demo_eps_2) << "\n  demo_episodes_limit: "
    << c.demo_episodes_limit << "\n  epsilon_start: " << d(c.epsilon_start)
    << "\n  delta_start: " << d(c.delta_start) << "\n  xi: " << d(c.xi)
    << "\n  epsilon_floor: " << d(c.epsilon_floor) << "\n  delta_floor: " << d(c.delta_floor)
    << "\n";
  o << "agent:\n  algorithm: " << algorithm_name(s.algorithm)
    << "\n  max_objects: " << s.baseline.max_objects
    << "\n  baseline_actor_hidden: " << widths(s.baseline.actor_hidden)
    << "\n  baseline_critic_hidden: " << widths(s.baseline.critic_hidden)
    << "\n  actor_encoder: " << widths(a.actor.encoder)
    << "\n  actor_head: " << widths(a.actor.head)
    << "\n  critic_encoder: " << widths(a.critic.encoder)
    << "\n  critic_head: " << widths(a.critic.head)
    << "\n  layer_norm: " << (a.actor.layer_norm ? "true" : "false")
    << "\n  context_max: " << (a.actor.context_max ? "true" : "false")
    << "\n  preact_penalty: " << d(a.preact_penalty) << "\n  bc_weight: " << d(a.bc_weight)
    << "\n  actor_lr: " << d(a.actor_lr)
    << "\n  critic_lr: " << d(a.critic_lr) << "\n  tau: " << d(a.tau)
    << "\n  policy_delay: " << a.policy_delay << "\n  target_noise: " << d(a.target_noise)
    << "\n  target_noise_clip: " << d(a.target_noise_clip) << "\n  grad_clip: " << d(a.grad_clip)
    << "\n  seed: " << a.seed << "\n  search_d: " << offsets_text(a.search_d)
    << "\n  search_theta: " << offsets_text(a.search_theta)
    << "\n  critic_displacement: " << (a.critic_displacement ? "true" : "false")
    << "\n  veto_drag_m: " << d(a.veto_drag_m)
    << "\n  veto_graspable: " << (a.veto_graspable ? "true" : "false")
    << "\n  lookahead: " << a.lookahead
    << "\n  lookahead_value: " << (a.lookahead_value ? "true" : "false")
    << "\n  lookahead_depth: " << a.lookahead_depth
    << "\n  lookahead_rollout: " << a.lookahead_rollout
    << "\n  lookahead_actions: " << (a.lookahead_actions ? "true" : "false")
    << "\n  lookahead_actions_slack: " << d(a.lookahead_actions_slack)
    << "\n  lookahead_expert: " << (a.lookahead_expert ? "true" : "false")
    << "\n  lookahead_refine_d: " << offsets_text(a.lookahead_refine_d)
    << "\n  lookahead_refine_theta: " << offsets_text(a.lookahead_refine_theta)
    << "\n  lookahead_refine_rounds: " << a.lookahead_refine_rounds
    << "\n  lookahead_refine_top: " << a.lookahead_refine_top
    << "\n  lookahead_cut: " << (a.lookahead_cut ? "true" : "false")
    << "\n  margin_weight: " << d(a.margin_weight) << "\n  margin: " << d(a.margin)
    << "\n  bc_demo_unfiltered: " << (a.bc_demo_unfiltered ? "true" : "false") << "\n";
  o << "replay:\n  capacity_transitions: " << r.capacity_transitions
    << "\n  capacity_bytes: " << r.capacity_bytes << "\n  demo_fraction: " << d(r.demo_fraction)
    << "\n  n_step: " << r.n_step << "\n  gamma: " << d(r.gamma) << "\n";
  o << "observation:\n  ego_size: " << s.observation.ego_size
    << "\n  ego_window: " << d(s.observation.ego_window)
    << "\n  ego_coverage: " << (s.observation.ego_coverage ? "true" : "false")
    << "\n  ego_channels: " << flags(s.observation.ego_channels) << "\n";
  return o.str();
}

}  // namespace flatslide
