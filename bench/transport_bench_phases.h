// The measured phases of transport_bench: what each one measures is the
// header comment of transport_bench.cc. Each phase forks its own processes
// (transport_bench_proc.h), checks that what was published arrived, prints
// its human-readable lines and returns its figures; run() in
// transport_bench.cc prints the JSON line.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "flatslide/transition.h"
#include "flatslide/transport.h"
#include "transport_bench_proc.h"

namespace flatslide::bench {

struct Options {
  int batches = 400;        // raw transitions phase: batches published
  int requests = 200;       // sample round trips measured (after 20 warm-up)
  int weights = 20;         // raw 2 MB weights packets
  int actor_steps = 1000;   // env steps of each actor run (in-process, DDS)
  int packets = 50;         // default weights packets at 10 Hz
  int subscribers = 4;      // weights subscriber processes
  int replay_transitions = 200000;  // transitions inserted into the replay core
  int samples = 2000;       // 128-transition sample() calls on the replay core
  bool shared_memory = false;  // the DDS phases over shared memory + UDP, else UDP only
  std::vector<std::string> security;  // DDS-Security levels measured after the plain run
  std::string security_dir;           // deploy/security/make_pki.sh's folder for them
};

int64_t now_ns();                               // CLOCK_MONOTONIC, ns
double seconds_since(Clock::time_point t0);
// `base` with its own topic prefix, so phases never see each other's samples.
transport::TransportConfig phase_config(const transport::TransportConfig& base,
                                        const std::string& phase);
// n synthetic transitions of `objects` objects, seeded.
std::vector<Transition> make_transitions(int n, int objects, uint64_t seed = 1);

// replay_insert_per_s, replay_sample_per_s (transport_bench_core.cc).
struct ReplayCoreResult {
  double insert_per_s = 0, sample_per_s = 0;
  int64_t inserted = 0, sampled = 0;
};
ReplayCoreResult replay_core_phase(const Options& o);

// actor_steps_per_s_inprocess / _dds (transport_bench_core.cc).
struct ActorRun {
  int64_t steps = 0, transitions = 0, batches = 0, episodes = 0;
  double seconds = 0;
  double steps_per_s() const { return static_cast<double>(steps) / seconds; }
};

struct ActorResult {
  ActorRun inprocess, dds;
  int64_t received = 0;
  double delivery_ms = 0;  // last receipt in the replay - the actor's last write()
};
ActorResult actor_phase(const transport::TransportConfig& base, const Options& o);

// weights_latency_ms_p50 / _p99 (transport_bench_topics.cc).
struct WeightsResult {
  size_t blob_bytes = 0;
  int64_t pairs = 0, expected = 0;
  double p50 = 0, p99 = 0, max = 0, p99_later = 0;
};
WeightsResult weights_phase(const transport::TransportConfig& base, const Options& o);

// transitions_per_s, sample_rtt_*, weights_latency_ms (transport_bench_topics.cc).
struct RawResult {
  double tps = 0, rtt_p50 = 0, rtt_p95 = 0, weights_ms = 0;
};
RawResult raw_phase(const transport::TransportConfig& base, const Options& o);

// Takes batches from `r` until `expected` transitions arrived or none for
// `idle`: how many, and now_ns() at the last take (0: none).
struct TakenTransitions {
  int64_t transitions = 0, last_ns = 0;
};
TakenTransitions take_transitions(transport::Reader<protocol::TransitionBatch>& r, int64_t expected,
                                  std::chrono::seconds idle);

// Transitions/s with one role per process (transport_bench_security.cc).
double transitions_phase(const transport::TransportConfig& base, const Options& o);

}  // namespace flatslide::bench
