#include "flatslide/metrics_writer.h"

#include <filesystem>
#include <ctime>
#include <stdexcept>

namespace flatslide {

MetricsWriter::MetricsWriter(const std::string& path, bool append) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write metrics to " + path);
}

MetricsWriter::~MetricsWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void MetricsWriter::episode(int64_t env_steps, int64_t episode, int objects, int targets,
                            int actions, const std::string& end, int mu, bool demo_start) {
  std::fprintf(file_,
               "{\"type\":\"episode\",\"env_steps\":%lld,\"episode\":%lld,\"objects\":%d,"
               "\"targets\":%d,\"actions\":%d,\"end\":\"%s\",\"success\":%s,"
               "\"curriculum/mu\":%d,\"demo_start\":%s}\n",
               (long long)env_steps, (long long)episode, objects, targets, actions, end.c_str(),
               end == "success" ? "true" : "false", mu, demo_start ? "true" : "false");
  std::fflush(file_);
}

void MetricsWriter::update(int64_t env_steps, int64_t updates, const UpdateStats& s,
                           double updates_per_s, size_t buffer_size, int64_t skipped_steps) {
  std::fprintf(file_,
               "{\"type\":\"update\",\"env_steps\":%lld,\"updates\":%lld,\"losses/critic\":%.6g,"
               "\"losses/actor\":%.6g,\"q/mean\":%.6g,\"q/target_mean\":%.6g,"
               "\"grad/critic_norm\":%.6g,\"bc/share\":%.4f,\"margin/share\":%.4f,"
               "\"optim/skipped_steps\":%lld,\"updates_per_s\":%.3f,"
               "\"replay/size\":%zu,\"time\":%lld}\n",
               (long long)env_steps, (long long)updates, s.critic_loss, s.actor_loss, s.q_mean,
               s.target_mean, s.critic_grad_norm, s.bc_share, s.margin_share,
               (long long)skipped_steps, updates_per_s, buffer_size, (long long)std::time(nullptr));
  std::fflush(file_);
}

void MetricsWriter::eval(int64_t env_steps, int64_t updates, int objects, int targets,
                         int episodes, double success_rate, double mean_actions, int falls) {
  std::fprintf(file_,
               "{\"type\":\"eval\",\"env_steps\":%lld,\"updates\":%lld,\"objects\":%d,"
               "\"targets\":%d,\"episodes\":%d,\"success_rate\":%.4f,\"mean_actions\":%.3f,"
               "\"falls\":%d}\n",
               (long long)env_steps, (long long)updates, objects, targets, episodes, success_rate,
               mean_actions, falls);
  std::fflush(file_);
}

void MetricsWriter::eval(int64_t env_steps, int64_t updates, const std::string& suite,
                         int episodes, double success_rate, double mean_actions, int falls) {
  std::fprintf(file_,
               "{\"type\":\"eval\",\"env_steps\":%lld,\"updates\":%lld,\"suite\":\"%s\","
               "\"episodes\":%d,\"success_rate\":%.4f,\"mean_actions\":%.3f,\"falls\":%d}\n",
               (long long)env_steps, (long long)updates, suite.c_str(), episodes, success_rate,
               mean_actions, falls);
  std::fflush(file_);
}

}  // namespace flatslide
