#include "flatslide/evaluator.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "flatslide/nn/serialize.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"
#include "flatslide/weights_codec.h"

namespace flatslide {

std::string validate(const EvaluatorConfig& c) {
  if (c.every_versions < 1) return "evaluator.every_versions must be >= 1";
  if (c.suites.empty()) return "evaluator.suites must name at least one suite";
  if (c.episodes_per_suite < 0) return "evaluator.episodes_per_suite must be >= 0";
  return "";
}

namespace {
std::filesystem::path suite_path(const EvaluatorConfig& c, const std::string& name) {
  std::filesystem::path dir(c.suites_dir);
  if (dir.is_relative()) dir = std::filesystem::path(repository_root()) / dir;
  return dir / (name + ".yaml");
}
}  // namespace

struct EvaluatorCore::Impl {
  AppConfig app;
  EvaluatorConfig config;
  SlideEnv env;
  std::unique_ptr<Agent> agent;
  std::vector<Suite> suites;
  std::FILE* file = nullptr;
  uint64_t round_version = 0;      // the version being evaluated (0: idle)
  int64_t round_updates = 0;
  std::size_t next_suite = 0;
  std::size_t next_scene = 0;      // of the suite under way
  EpisodeTally tally;              // of its episodes so far
  AgentEpisode episode;            // scene next_scene's, while in_episode
  bool in_episode = false;
  uint64_t last_done = 0;
  std::optional<protocol::WeightsPacket> waiting;  // due, arrived mid-round

  bool start_round(const protocol::WeightsPacket& packet, std::string* error) {
    try {
      unpack_weights(packet, *agent);
    } catch (const nn::WeightsError& e) {
      if (error) *error = e.what();
      return false;
    }
    round_version = packet.version;
    round_updates = packet.learner_updates;
    next_suite = 0;
    next_scene = 0;
    tally = {};
    in_episode = false;
    return true;
  }

  Impl(const AppConfig& a, const EvaluatorConfig& c, std::unique_ptr<Agent> ag)
      : app(a), config(c), env(EnvConfig{a.sim, a.task, a.reward}), agent(std::move(ag)) {
    if (!agent) throw std::invalid_argument("EvaluatorCore: no agent");
  }
  ~Impl() {
    if (file) std::fclose(file);
  }
};

EvaluatorCore::EvaluatorCore(const AppConfig& app, const EvaluatorConfig& config,
                             std::unique_ptr<Agent> agent, const std::filesystem::path& out_dir)
    : impl_(std::make_unique<Impl>(app, config, std::move(agent))) {
  if (const std::string why = validate(config); !why.empty()) throw std::invalid_argument(why);
  for (const std::string& name : config.suites) {
    Suite s = load_suite_file(suite_path(config, name).string());
    const std::size_t keep = config.episodes_per_suite;
    if (keep > 0 && s.scenes.size() > keep) s.scenes.resize(keep);
    s.name = name;
    impl_->suites.push_back(std::move(s));
  }
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path path = out_dir / "evals.jsonl";
  impl_->file = std::fopen(path.c_str(), "a");
  if (!impl_->file) throw std::runtime_error("cannot write " + path.string());
}

EvaluatorCore::~EvaluatorCore() = default;

bool EvaluatorCore::offer(const protocol::WeightsPacket& packet, std::string* error) {
  Impl& s = *impl_;
  const bool due = packet.version % uint64_t(s.config.every_versions) == 0;
  if (!due || packet.version <= s.round_version || packet.version <= s.last_done) return true;
  if (s.round_version != 0) {
    if (const std::string why = protocol::validate(packet); !why.empty()) {
      if (error) *error = why;
      return false;
    }
    s.waiting = packet;
    return true;
  }
  return s.start_round(packet, error);
}

std::optional<protocol::EvalReport> EvaluatorCore::run_next() {
  Impl& s = *impl_;
  if (s.round_version == 0) return std::nullopt;
  const Suite& suite = s.suites[s.next_suite];
  if (s.next_scene < suite.scenes.size()) {  // a suite of no scenes reports at once
    if (!s.in_episode) {
      s.episode.start(s.env, suite.scenes[s.next_scene], s.app.seed + s.next_scene);
      s.in_episode = true;
    }
    if (!s.episode.step(s.env, *s.agent, s.tally)) return std::nullopt;
    s.in_episode = false;
    ++s.next_scene;
  }
  if (s.next_scene < suite.scenes.size()) return std::nullopt;
  const EpisodeTally t = std::exchange(s.tally, {});
  s.next_scene = 0;
  protocol::EvalReport r;
  r.weights_version = s.round_version;
  r.learner_updates = s.round_updates;
  r.suite = suite.name;
  r.episodes = t.episodes;
  r.success_rate = t.success_rate();
  r.mean_actions = t.mean_actions();
  r.falls = t.falls;
  std::fprintf(s.file,
               "{\"type\":\"eval\",\"weights_version\":%llu,\"updates\":%lld,\"suite\":\"%s\","
               "\"episodes\":%d,\"success_rate\":%.4f,\"mean_actions\":%.3f,\"falls\":%d}\n",
               (unsigned long long)r.weights_version, (long long)r.learner_updates,
               r.suite.c_str(), r.episodes, r.success_rate, r.mean_actions, r.falls);
  std::fflush(s.file);
  if (++s.next_suite == s.suites.size()) {
    s.last_done = s.round_version;
    s.round_version = 0;
    if (s.waiting) {
      const protocol::WeightsPacket next = std::move(*s.waiting);
      s.waiting.reset();
      s.start_round(next, nullptr);  // validated on arrival; a mismatch leaves it idle
    }
  }
  return r;
}

bool EvaluatorCore::busy() const { return impl_->round_version != 0; }
uint64_t EvaluatorCore::last_evaluated_version() const { return impl_->last_done; }

}  // namespace flatslide
