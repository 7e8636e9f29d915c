// fnv1a64 and validate() of every message of protocol.h: the receivers' gate.
#include "flatslide/protocol.h"

#include <cmath>
#include <string>

#include "flatslide/task.h"

namespace flatslide::protocol {
namespace {

// "<name> is <value>" when not finite, else empty.
std::string finite(const char* name, double v) {
  return std::isfinite(v) ? std::string() : std::string(name) + " is " + std::to_string(v);
}

std::string too_long(const char* name, std::size_t size, std::size_t max) {
  return std::string(name) + " has " + std::to_string(size) + " entries (at most " +
         std::to_string(max) + " allowed)";
}

// Each transition, prefixed with its index; also the reward terms
// validate(Transition) leaves out.
std::string check_transitions(const std::vector<Transition>& ts) {
  for (std::size_t i = 0; i < ts.size(); ++i) {
    std::string e = validate(ts[i]);
    if (e.empty()) e = finite("reward.fall", ts[i].reward.fall);
    if (e.empty()) e = finite("reward.shaping", ts[i].reward.shaping);
    if (!e.empty()) return "transitions[" + std::to_string(i) + "]: " + e;
  }
  return {};
}

bool known_end(const std::string& end) {
  for (EpisodeEnd e : {EpisodeEnd::kSuccess, EpisodeEnd::kFell, EpisodeEnd::kStepLimit,
                       EpisodeEnd::kUnstable}) {
    if (end == episode_end_name(e)) return true;
  }
  return false;
}

std::string check_figures(const ReplayFigures& f) {
  if (f.inserts < 0) return "figures.inserts " + std::to_string(f.inserts) + " is negative";
  if (f.samples < 0) return "figures.samples " + std::to_string(f.samples) + " is negative";
  return {};
}

}  // namespace

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 14695981039346656037ull;  // FNV offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  return h;
}

std::string validate(const TransitionBatch& m) {
  if (m.transitions.empty()) return "transitions is empty";
  if (m.transitions.size() > kMaxBatchTransitions) {
    return too_long("transitions", m.transitions.size(), kMaxBatchTransitions);
  }
  return check_transitions(m.transitions);
}

std::string validate(const EpisodeResult& m) {
  if (m.objects < 1 || m.objects > kMaxObjects) {
    return "objects " + std::to_string(m.objects) + " is outside [1, " +
           std::to_string(kMaxObjects) + "]";
  }
  if (m.targets < 0 || m.targets > m.objects) {
    return "targets " + std::to_string(m.targets) + " is outside [0, objects]";
  }
  if (m.actions < 0) return "actions " + std::to_string(m.actions) + " is negative";
  if (!known_end(m.end)) return "end '" + m.end.substr(0, 64) + "' is no episode end";
  return finite("episode_return", m.episode_return);
}

std::string validate(const WeightsPacket& m) {
  if (m.version == 0) return "version is 0 (publishes count from 1)";
  if (m.learner_updates < 0) return "learner_updates is negative";
  if (m.architecture.empty()) return "architecture is empty";
  if (m.architecture.size() > kMaxText) return too_long("architecture", m.architecture.size(), kMaxText);
  if (m.blob.empty()) return "blob is empty";
  if (m.blob.size() > kMaxWeightsBytes) return too_long("blob", m.blob.size(), kMaxWeightsBytes);
  if (fnv1a64(m.blob) != m.checksum) return "checksum does not match fnv1a64(blob)";
  return {};
}

std::string validate(const CurriculumBroadcast& m) {
  const CurriculumState& s = m.state;
  if (m.version == 0) return "version is 0 (publishes count from 1)";
  if (s.mu < 1 || s.mu > kMaxObjects) return "state.mu " + std::to_string(s.mu) + " is out of range";
  if (s.paper_targets < 1) return "state.paper_targets is below 1";
  if (std::string e = finite("state.zeta", s.zeta); !e.empty()) return e;
  if (s.zeta < 0 || s.zeta > 1) return "state.zeta is outside [0, 1]";
  if (!(s.epsilon >= 0 && s.epsilon <= 1)) return "state.epsilon is outside [0, 1]";
  if (!(s.delta >= 0 && std::isfinite(s.delta))) return "state.delta is negative or not finite";
  if (s.episodes < 0) return "state.episodes is negative";
  if (s.window_objects.size() != s.window_successes.size()) {
    return "state.window_objects and state.window_successes differ in length";
  }
  return {};
}

std::string validate(const SampleRequest& m) {
  if (m.batch_size == 0 || m.batch_size > kMaxBatchTransitions) {
    return "batch_size " + std::to_string(m.batch_size) + " is outside [1, " +
           std::to_string(kMaxBatchTransitions) + "]";
  }
  return {};
}

std::string validate(const SampleReply& m) {
  const auto status = static_cast<int>(m.status);
  if (status > static_cast<int>(SampleStatus::kNotReady)) {
    return "status " + std::to_string(status) + " is no SampleStatus";
  }
  if (m.transitions.size() > kMaxBatchTransitions) {
    return too_long("transitions", m.transitions.size(), kMaxBatchTransitions);
  }
  if (m.status == SampleStatus::kOk && m.transitions.empty()) return "status ok with no transitions";
  if (m.status != SampleStatus::kOk && !m.transitions.empty()) return "transitions with status not ok";
  if (m.demo_count > m.transitions.size()) return "demo_count exceeds the transitions";
  if (std::string e = check_figures(m.figures); !e.empty()) return e;
  return check_transitions(m.transitions);
}

std::string validate(const Command& m) {
  const auto kind = static_cast<int>(m.kind);
  if (kind > static_cast<int>(Command::Kind::kStop)) {
    return "kind " + std::to_string(kind) + " is no Command::Kind";
  }
  if (m.directory.size() > kMaxText) return too_long("directory", m.directory.size(), kMaxText);
  if (m.kind == Command::Kind::kCheckpoint && m.directory.empty()) {
    return "directory is empty for a checkpoint";
  }
  return {};
}

std::string validate(const StatusReport& m) {
  if (m.process.empty() || m.process.size() > 64) return "process is empty or too long";
  if (!(m.uptime_s >= 0 && std::isfinite(m.uptime_s))) return "uptime_s is negative or not finite";
  if (m.values.size() > kMaxStatusValues) return too_long("values", m.values.size(), kMaxStatusValues);
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    const std::string at = "values[" + std::to_string(i) + "]";
    if (m.values[i].first.empty() || m.values[i].first.size() > 64) return at + " name is empty or too long";
    if (!std::isfinite(m.values[i].second)) return at + " (" + m.values[i].first + ") is not finite";
  }
  if (m.note.size() > kMaxText) return too_long("note", m.note.size(), kMaxText);
  return {};
}

std::string validate(const EvalReport& m) {
  if (m.suite.empty() || m.suite.size() > 256) return "suite is empty or too long";
  if (m.episodes < 1) return "episodes " + std::to_string(m.episodes) + " is below 1";
  if (!(m.success_rate >= 0 && m.success_rate <= 1)) return "success_rate is outside [0, 1]";
  if (!(m.mean_actions >= 0 && std::isfinite(m.mean_actions))) return "mean_actions is negative or not finite";
  if (m.falls < 0 || m.falls > m.episodes) return "falls is outside [0, episodes]";
  if (m.learner_updates < 0) return "learner_updates is negative";
  return {};
}

}  // namespace flatslide::protocol
