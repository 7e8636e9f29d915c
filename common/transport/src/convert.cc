// The messages of protocol.h between protocol and IDL form.
#include "convert.h"

#include <string>

namespace flatslide::transport {
namespace {

// std::string and Fast CDR's fixed_string alike.
template <class S>
std::string text(const S& s) {
  return std::string(s.c_str(), s.size());
}

void transitions_to_idl(const std::vector<Transition>& in, std::vector<msg::Transition>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) to_idl(in[i], out[i]);
}

std::string transitions_from_idl(const std::vector<msg::Transition>& in, std::vector<Transition>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    std::string e = from_idl(in[i], out[i]);
    if (!e.empty()) return "transitions[" + std::to_string(i) + "]: " + e;
  }
  return {};
}

void figures_to_idl(const protocol::ReplayFigures& in, msg::ReplayFigures& out) {
  out.train_size(in.train_size);
  out.demo_size(in.demo_size);
  out.train_bytes(in.train_bytes);
  out.demo_bytes(in.demo_bytes);
  out.inserts(in.inserts);
  out.samples(in.samples);
  out.pending(in.pending);
  out.lost_batches(in.lost_batches);
  out.duplicate_batches(in.duplicate_batches);
  out.rejected_transitions(in.rejected_transitions);
}

void figures_from_idl(const msg::ReplayFigures& in, protocol::ReplayFigures& out) {
  out = {in.train_size(), in.demo_size(), in.train_bytes(), in.demo_bytes(), in.inserts(), in.samples(),
         in.pending(), in.lost_batches(), in.duplicate_batches(), in.rejected_transitions()};
}

}  // namespace

void to_idl(const protocol::TransitionBatch& in, msg::TransitionBatch& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.actor_id(in.actor_id);
  out.incarnation(in.incarnation);
  out.sequence_number(in.sequence);
  out.demo(in.demo);
  transitions_to_idl(in.transitions, out.transitions());
}

std::string from_idl(const msg::TransitionBatch& in, protocol::TransitionBatch& out) {
  out.actor_id = in.actor_id();
  out.incarnation = in.incarnation();
  out.sequence = in.sequence_number();
  out.demo = in.demo();
  return transitions_from_idl(in.transitions(), out.transitions);
}

void to_idl(const protocol::EpisodeResult& in, msg::EpisodeResult& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.actor_id(in.actor_id);
  out.incarnation(in.incarnation);
  out.episode_id(in.episode_id);
  out.objects(in.objects);
  out.targets(in.targets);
  out.success(in.success);
  out.actions(in.actions);
  out.fell(in.fell);
  out.from_demo_state(in.from_demo_state);
  out.end(in.end);
  out.weights_version(in.weights_version);
  out.curriculum_version(in.curriculum_version);
  out.episode_return(in.episode_return);
  out.greedy(in.greedy);
}

std::string from_idl(const msg::EpisodeResult& in, protocol::EpisodeResult& out) {
  out.actor_id = in.actor_id();
  out.incarnation = in.incarnation();
  out.episode_id = in.episode_id();
  out.objects = in.objects();
  out.targets = in.targets();
  out.success = in.success();
  out.actions = in.actions();
  out.fell = in.fell();
  out.from_demo_state = in.from_demo_state();
  out.end = text(in.end());
  out.weights_version = in.weights_version();
  out.curriculum_version = in.curriculum_version();
  out.episode_return = in.episode_return();
  out.greedy = in.greedy();
  return {};
}

void to_idl(const protocol::WeightsPacket& in, msg::WeightsPacket& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.version(in.version);
  out.learner_updates(in.learner_updates);
  out.architecture(in.architecture);
  out.blob().assign(in.blob.begin(), in.blob.end());
  out.checksum(in.checksum);
}

std::string from_idl(const msg::WeightsPacket& in, protocol::WeightsPacket& out) {
  out.version = in.version();
  out.learner_updates = in.learner_updates();
  out.architecture = text(in.architecture());
  out.blob.assign(in.blob().begin(), in.blob().end());
  out.checksum = in.checksum();
  return {};
}

void to_idl(const protocol::CurriculumBroadcast& in, msg::CurriculumBroadcast& out) {
  const CurriculumState& s = in.state;
  out.protocol_version(protocol::kProtocolVersion);
  out.version(in.version);
  out.mu(s.mu);
  out.paper_targets(s.paper_targets);
  out.zeta(s.zeta);
  out.epsilon(s.epsilon);
  out.delta(s.delta);
  out.episodes(s.episodes);
  out.window_objects(s.window_objects);
  out.window_successes(s.window_successes);
  out.rng(s.rng);
}

std::string from_idl(const msg::CurriculumBroadcast& in, protocol::CurriculumBroadcast& out) {
  CurriculumState& s = out.state;
  out.version = in.version();
  s.mu = in.mu();
  s.paper_targets = in.paper_targets();
  s.zeta = in.zeta();
  s.epsilon = in.epsilon();
  s.delta = in.delta();
  s.episodes = in.episodes();
  s.window_objects = in.window_objects();
  s.window_successes = in.window_successes();
  s.rng = text(in.rng());
  return {};
}

void to_idl(const protocol::SampleRequest& in, msg::SampleRequest& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.learner_id(in.learner_id);
  out.request_id(in.request_id);
  out.batch_size(in.batch_size);
}

std::string from_idl(const msg::SampleRequest& in, protocol::SampleRequest& out) {
  out = {in.learner_id(), in.request_id(), in.batch_size()};
  return {};
}

void to_idl(const protocol::SampleReply& in, msg::SampleReply& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.learner_id(in.learner_id);
  out.request_id(in.request_id);
  out.status(static_cast<uint8_t>(in.status));
  out.demo_count(in.demo_count);
  transitions_to_idl(in.transitions, out.transitions());
  figures_to_idl(in.figures, out.figures());
}

std::string from_idl(const msg::SampleReply& in, protocol::SampleReply& out) {
  if (in.status() > static_cast<uint8_t>(protocol::SampleStatus::kNotReady)) {
    return "status " + std::to_string(in.status()) + " is no SampleStatus";
  }
  out.learner_id = in.learner_id();
  out.request_id = in.request_id();
  out.status = static_cast<protocol::SampleStatus>(in.status());
  out.demo_count = in.demo_count();
  figures_from_idl(in.figures(), out.figures);
  return transitions_from_idl(in.transitions(), out.transitions);
}

void to_idl(const protocol::Command& in, msg::Command& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.kind(static_cast<uint8_t>(in.kind));
  out.id(in.id);
  out.directory(in.directory);
}

std::string from_idl(const msg::Command& in, protocol::Command& out) {
  if (in.kind() > static_cast<uint8_t>(protocol::Command::Kind::kStop)) {
    return "kind " + std::to_string(in.kind()) + " is no Command::Kind";
  }
  out.kind = static_cast<protocol::Command::Kind>(in.kind());
  out.id = in.id();
  out.directory = text(in.directory());
  return {};
}

void to_idl(const protocol::StatusReport& in, msg::StatusReport& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.process(in.process);
  out.id(in.id);
  out.incarnation(in.incarnation);
  out.uptime_s(in.uptime_s);
  out.values().resize(in.values.size());
  for (std::size_t i = 0; i < in.values.size(); ++i) {
    out.values()[i].name(in.values[i].first);
    out.values()[i].value(in.values[i].second);
  }
  out.note(in.note);
}

std::string from_idl(const msg::StatusReport& in, protocol::StatusReport& out) {
  out.process = text(in.process());
  out.id = in.id();
  out.incarnation = in.incarnation();
  out.uptime_s = in.uptime_s();
  out.values.clear();
  for (const msg::NamedValue& v : in.values()) out.values.emplace_back(text(v.name()), v.value());
  out.note = text(in.note());
  return {};
}

void to_idl(const protocol::EvalReport& in, msg::EvalReport& out) {
  out.protocol_version(protocol::kProtocolVersion);
  out.weights_version(in.weights_version);
  out.learner_updates(in.learner_updates);
  out.suite(in.suite);
  out.episodes(in.episodes);
  out.success_rate(in.success_rate);
  out.mean_actions(in.mean_actions);
  out.falls(in.falls);
}

std::string from_idl(const msg::EvalReport& in, protocol::EvalReport& out) {
  out.weights_version = in.weights_version();
  out.learner_updates = in.learner_updates();
  out.suite = text(in.suite());
  out.episodes = in.episodes();
  out.success_rate = in.success_rate();
  out.mean_actions = in.mean_actions();
  out.falls = in.falls();
  return {};
}

}  // namespace flatslide::transport
