// Helpers of the transport tests: a per-process domain and topic prefix,
// seeded messages, waiting for matches and samples (generous time-outs,
// never timed assertions), field-by-field equality of the messages.
#pragma once

#include <unistd.h>

#include <chrono>
#include <random>
#include <string>
#include <thread>

#include "flatslide/transport.h"

namespace flatslide::transport::test {

// Domain and prefix from the pid: concurrent test processes do not cross.
inline TransportConfig test_config() {
  TransportConfig c;
  c.domain_id = 1 + static_cast<int>(getpid() % 232);
  c.profiles_file = std::string(FLATSLIDE_SOURCE_DIR) + "/deploy/dds/profiles.xml";
  c.topic_prefix = "test" + std::to_string(getpid());
  return c;
}

inline constexpr std::chrono::seconds kPatience{15};  // generous: only a failure waits this long

// Polls `ready` until true or kPatience passes.
template <class F>
bool eventually(F ready) {
  const auto end = std::chrono::steady_clock::now() + kPatience;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

template <class W, class R>
bool matched(const W& w, const R& r) {
  return eventually([&] { return w.matched() > 0 && r.matched() > 0; });
}

// The next valid message of `r` within kPatience.
template <class R, class T>
bool receive(R& r, T& out) {
  const auto end = std::chrono::steady_clock::now() + kPatience;
  while (std::chrono::steady_clock::now() < end) {
    if (r.take(out)) return true;
    r.wait(std::chrono::milliseconds(100));
  }
  return false;
}

Transition random_transition(std::mt19937_64& rng, int objects);
protocol::TransitionBatch random_batch(std::mt19937_64& rng, int transitions, int objects);
protocol::WeightsPacket random_weights(std::mt19937_64& rng, std::size_t bytes, uint64_t version);
protocol::SampleReply random_reply(std::mt19937_64& rng, uint32_t learner, int transitions, int objects);

bool same(const protocol::TransitionBatch& a, const protocol::TransitionBatch& b);
bool same(const protocol::EpisodeResult& a, const protocol::EpisodeResult& b);
bool same(const protocol::WeightsPacket& a, const protocol::WeightsPacket& b);
bool same(const protocol::CurriculumBroadcast& a, const protocol::CurriculumBroadcast& b);
bool same(const protocol::SampleRequest& a, const protocol::SampleRequest& b);
bool same(const protocol::SampleReply& a, const protocol::SampleReply& b);
bool same(const protocol::Command& a, const protocol::Command& b);
bool same(const protocol::StatusReport& a, const protocol::StatusReport& b);
bool same(const protocol::EvalReport& a, const protocol::EvalReport& b);

}  // namespace flatslide::transport::test
