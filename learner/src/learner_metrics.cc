#include "learner_metrics.h"

#include <ctime>
#include <stdexcept>

namespace flatslide {

LearnerMetrics::LearnerMetrics(const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  file_ = std::fopen(path.c_str(), "a");
  if (file_ == nullptr) throw std::runtime_error("cannot write metrics to " + path.string());
}

LearnerMetrics::~LearnerMetrics() {
  if (file_ != nullptr) std::fclose(file_);
}

void LearnerMetrics::episode(const LearnerCounters& c, const protocol::EpisodeResult& r, int mu) {
  std::fprintf(file_,
               "{\"type\":\"episode\",\"env_steps\":%lld,\"episode\":%lld,\"objects\":%d,"
               "\"targets\":%d,\"actions\":%d,\"end\":\"%s\",\"success\":%s,"
               "\"curriculum/mu\":%d,\"actor\":%u,\"demo_start\":%s,\"greedy\":%s,"
               "\"weights_version\":%llu,\"updates\":%lld}\n",
               (long long)c.env_steps, (long long)c.episodes, r.objects, r.targets, r.actions,
               r.end.c_str(), r.success ? "true" : "false", mu, r.actor_id,
               r.from_demo_state ? "true" : "false", r.greedy ? "true" : "false",
               (unsigned long long)r.weights_version,
               (long long)c.updates);
  std::fflush(file_);
}

void LearnerMetrics::update(const LearnerCounters& c, const UpdateStats& s) {
  std::fprintf(file_,
               "{\"type\":\"update\",\"env_steps\":%lld,\"updates\":%lld,\"losses/critic\":%.6g,"
               "\"losses/actor\":%.6g,\"q/mean\":%.6g,\"q/target_mean\":%.6g,"
               "\"grad/critic_norm\":%.6g,\"bc/share\":%.4f,\"margin/share\":%.4f,"
               "\"optim/skipped_steps\":%lld,\"weights_version\":%llu,"
               "\"time\":%lld}\n",
               (long long)c.env_steps, (long long)c.updates, s.critic_loss, s.actor_loss,
               s.q_mean, s.target_mean, s.critic_grad_norm, s.bc_share, s.margin_share,
               (long long)c.skipped_steps, (unsigned long long)c.weights_version,
               (long long)std::time(nullptr));
  std::fflush(file_);
}

void LearnerMetrics::eval(const LearnerCounters& c, const protocol::EvalReport& r) {
  std::fprintf(file_,
               "{\"type\":\"eval\",\"env_steps\":%lld,\"updates\":%lld,\"suite\":\"%s\","
               "\"episodes\":%d,\"success_rate\":%.4f,\"mean_actions\":%.3f,\"falls\":%d,"
               "\"weights_version\":%llu}\n",
               (long long)c.env_steps, (long long)r.learner_updates, r.suite.c_str(), r.episodes,
               r.success_rate, r.mean_actions, r.falls, (unsigned long long)r.weights_version);
  std::fflush(file_);
}

}  // namespace flatslide
