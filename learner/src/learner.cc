#include "flatslide/learner.h"

#include <array>
#include <deque>
#include <fstream>
#include <optional>
#include <random>
#include <stdexcept>

#include "flatslide/atomic_dir.h"
#include "flatslide/weights_codec.h"
#include "learner_metrics.h"

namespace flatslide {

std::string validate(const LearnerConfig& c) {
  if (c.batch_size < 1 || c.batch_size > int(protocol::kMaxBatchTransitions)) {
    return "learner.batch_size must be in [1, 4096]";
  }
  if (c.publish_every_updates < 1) return "learner.publish_every_updates must be >= 1";
  if (c.checkpoint_every_updates < 0) return "learner.checkpoint_every_updates must be >= 0";
  if (c.max_updates < 0) return "learner.max_updates must be >= 0";
  if (c.broadcast_every_episodes < 1) return "learner.broadcast_every_episodes must be >= 1";
  if (c.log_every_updates < 1) return "learner.log_every_updates must be >= 1";
  return "";
}

namespace {
constexpr int kLearnerFileVersion = 1;
constexpr std::size_t kRecent = 100;  // episode results per object count kept for the progress line

LearnerConfig checked(const LearnerConfig& c) {
  if (const std::string why = validate(c); !why.empty()) throw std::invalid_argument(why);
  return c;
}
}  // namespace

struct LearnerCore::Impl {
  LearnerConfig config;
  std::unique_ptr<Agent> agent;
  std::mt19937_64 update_rng;
  std::optional<CurriculumController> curriculum;
  LearnerMetrics metrics;
  LearnerCounters counters;
  UpdateStats last;
  int64_t last_checkpoint_updates = 0;
  int64_t episodes_since_broadcast = 0;
  bool mu_changed = true;  // the first broadcast goes out at once
  std::array<std::deque<bool>, kMaxObjects + 1> recent;

  Impl(const AppConfig& app, const LearnerConfig& c, const LearnerModel& m,
       std::unique_ptr<Agent> a, const std::filesystem::path& out_dir)
      : config(checked(c)), agent(std::move(a)), update_rng(app.seed + 7),
        metrics(out_dir / "metrics.jsonl") {
    if (!agent) throw std::invalid_argument("LearnerCore: no agent");
    if (c.curriculum) curriculum.emplace(m.curriculum, app.seed + 11);
  }
};

LearnerCore::LearnerCore(const AppConfig& app, const LearnerConfig& config,
                         const LearnerModel& model, std::unique_ptr<Agent> agent,
                         const std::filesystem::path& out_dir)
    : impl_(std::make_unique<Impl>(app, config, model, std::move(agent), out_dir)) {}

LearnerCore::~LearnerCore() = default;

UpdateStats LearnerCore::train(const std::vector<Transition>& transitions, size_t demo_rows) {
  Impl& s = *impl_;
  s.last = s.agent->update(transitions, demo_rows, s.update_rng);
  ++s.counters.updates;
  s.counters.skipped_steps += s.last.skipped_steps;
  if (s.counters.updates % s.config.log_every_updates == 0) {
    s.metrics.update(s.counters, s.last);
  }
  return s.last;
}

bool LearnerCore::weights_due() const {
  const LearnerCounters& c = impl_->counters;
  return c.weights_version == 0 ||
         c.updates >= int64_t(c.weights_version) * impl_->config.publish_every_updates;
}

protocol::WeightsPacket LearnerCore::next_weights() {
  Impl& s = *impl_;
  return pack_weights(*s.agent, ++s.counters.weights_version);
}

void LearnerCore::on_episode(const protocol::EpisodeResult& r) {
  Impl& s = *impl_;
  ++s.counters.episodes;
  s.counters.env_steps += r.actions;
  if (r.objects >= 0 && r.objects <= kMaxObjects) {
    auto& q = s.recent[static_cast<size_t>(r.objects)];
    q.push_back(r.success);
    if (q.size() > kRecent) q.pop_front();
  }
  const int mu_before = s.curriculum ? s.curriculum->mu() : 0;
  const bool measures = !r.from_demo_state && (r.greedy || !s.config.zeta_from_greedy);
  if (s.curriculum && measures) s.curriculum->report(r.objects, r.success);
  ++s.episodes_since_broadcast;
  if (s.curriculum && s.curriculum->mu() != mu_before) s.mu_changed = true;
  s.metrics.episode(s.counters, r, curriculum_mu());
}

void LearnerCore::on_eval(const protocol::EvalReport& report) {
  impl_->metrics.eval(impl_->counters, report);
}

bool LearnerCore::curriculum_due() const {
  const Impl& s = *impl_;
  return s.curriculum &&
         (s.mu_changed || s.episodes_since_broadcast >= s.config.broadcast_every_episodes);
}

protocol::CurriculumBroadcast LearnerCore::next_curriculum() {
  Impl& s = *impl_;
  protocol::CurriculumBroadcast b;
  b.version = ++s.counters.curriculum_version;
  if (s.curriculum) b.state = s.curriculum->state();
  b.state.window_objects.clear();
  b.state.window_successes.clear();
  b.state.rng.clear();
  s.mu_changed = false;
  s.episodes_since_broadcast = 0;
  return b;
}

bool LearnerCore::checkpoint_due() const {
  const Impl& s = *impl_;
  return s.config.checkpoint_every_updates > 0 &&
         s.counters.updates - s.last_checkpoint_updates >= s.config.checkpoint_every_updates;
}

bool LearnerCore::done() const {
  return impl_->config.max_updates > 0 && impl_->counters.updates >= impl_->config.max_updates;
}

void LearnerCore::save(const std::filesystem::path& dir) {
  Impl& s = *impl_;
  write_directory_atomically(dir, [&](const std::filesystem::path& tmp) {
    s.agent->save(tmp / "agent");
    std::ofstream out(tmp / "learner.txt");
    out.precision(17);
    const LearnerCounters& c = s.counters;
    out << "version " << kLearnerFileVersion << "\nupdates " << c.updates << "\nepisodes "
        << c.episodes << "\nenv_steps " << c.env_steps << "\nweights_version "
        << c.weights_version << "\ncurriculum_version " << c.curriculum_version
        << "\nrejected_batches " << c.rejected_batches << "\nupdate_rng " << s.update_rng
        << "\n";
    if (s.curriculum) write_curriculum_state(out, s.curriculum->state());
    if (!out.flush()) throw std::runtime_error("cannot write " + (tmp / "learner.txt").string());
  });
  s.last_checkpoint_updates = s.counters.updates;
}

void LearnerCore::load(const std::filesystem::path& dir_in) {
  Impl& s = *impl_;
  const std::filesystem::path dir = readable_directory(dir_in);  // dir.old after a crash
  const std::string file = (dir / "learner.txt").string();
  const auto fail = [&](const std::string& what) { throw std::runtime_error(file + ": " + what); };
  std::ifstream in(file);
  if (!in) fail("cannot read (no checkpoint to resume from?)");
  std::string key;
  int version = 0;
  if (!(in >> key >> version) || key != "version" || version != kLearnerFileVersion) {
    fail("expected 'version 1'");
  }
  LearnerCounters c;
  auto read = [&](const char* name, auto& value) {
    if (!(in >> key >> value) || key != name) fail(std::string("expected '") + name + " ...'");
  };
  read("updates", c.updates);
  read("episodes", c.episodes);
  read("env_steps", c.env_steps);
  read("weights_version", c.weights_version);
  read("curriculum_version", c.curriculum_version);
  read("rejected_batches", c.rejected_batches);
  if (c.updates < 0 || c.episodes < 0 || c.env_steps < 0 || c.rejected_batches < 0) {
    fail("a negative counter");
  }
  std::mt19937_64 update_rng;
  read("update_rng", update_rng);
  std::optional<CurriculumState> curriculum;
  if (s.curriculum) curriculum = read_curriculum_state(in, file);
  // All or nothing: a bad agent file or curriculum leaves the core as it was.
  keep_agent_on_failure(*s.agent, [&] {
    s.agent->load(dir / "agent");
    if (curriculum) s.curriculum->restore(*curriculum);
  });
  s.update_rng = update_rng;
  c.skipped_steps = s.counters.skipped_steps;
  s.counters = c;
  s.last_checkpoint_updates = c.updates;
  s.mu_changed = true;
}

const LearnerCounters& LearnerCore::counters() const { return impl_->counters; }
int LearnerCore::curriculum_mu() const {
  return impl_->curriculum ? impl_->curriculum->mu() : 0;
}
double LearnerCore::recent_success(int objects) const {
  if (objects < 0 || objects > kMaxObjects) return -1;
  const auto& q = impl_->recent[static_cast<size_t>(objects)];
  if (q.empty()) return -1;
  int wins = 0;
  for (bool w : q) wins += w ? 1 : 0;
  return double(wins) / double(q.size());
}
const UpdateStats& LearnerCore::last_update() const { return impl_->last; }
Agent& LearnerCore::agent() { return *impl_->agent; }

}  // namespace flatslide
