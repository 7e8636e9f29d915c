// Speed of the distributed system's transport (flatslide_transport over
// Fast DDS) and of the cores it connects, on this host. Every DDS process is
// forked from a driver that never creates a DDS entity itself (Fast DDS
// threads do not survive fork); each forked process has its own Node
// (default transports: shared memory + UDP). One monotonic clock
// (CLOCK_MONOTONIC) serves every process, so cross-process latencies are
// differences of one clock. The figures, in the order they are measured:
//
//   replay_insert_per_s: the ReplayService core alone, in this process, no
//     DDS: receive() + drain() of batches of 32 transitions of 6 objects
//     (sequence-numbered, one actor) into a service with capacity 200000
//     and samples_per_insert 0 (no ratio); transitions inserted / wall s.
//   replay_sample_per_s: then sample() of 128-transition requests from
//     that full buffer (B_d empty: the whole batch comes from B_t);
//     transitions sampled / wall s.
//   actor_steps_per_s_inprocess: an ActorCore (default world, curriculum
//     off, 3 objects, 1 target, default ActorModel, id 0, incarnation 1:
//     random policy, no weights) steps --actor-steps times; each ready
//     batch goes straight to a ReplayService in the same process (receive
//     + drain), each episode result is counted (the service has no episode
//     input; the learner takes them). Env steps / wall s of that loop.
//   actor_steps_per_s_dds: the same actor (same seeds, same step count) in
//     a forked process publishes its batches and results through Node
//     writers; a second forked process runs a ReplayService fed by the
//     transitions and episodes readers and does nothing else. Env steps /
//     wall s of the actor's loop (step + write). The child reports what it
//     received (transitions, batches, results, inserts, lost / duplicate
//     batches) and the run fails unless it equals what was published.
//     The two runs alternate in chunks of 100 steps (each timed on its
//     own; ABBA order), so both see the same load from other processes on
//     this host.
//     MuJoCo stepping dominates both figures; their ratio is the cost of
//     distribution seen by an actor (write() + validate + serialisation,
//     and the replay process competing for the same cores).
//   weights_latency_ms_p50 / _p99: the default weights packet
//     (pack_weights of a PerObjectTd3Learner built like the learner's default:
//     ObservationBuilder(ObservationConfig{}, workspace, task).object_dim(),
//     PerObjectTd3Config{}, app.sim.primitive; blob size printed) published
//     --packets times at 10 Hz by one forked process to --subscribers
//     forked processes, each with its own Node and weights reader (RELIABLE,
//     TRANSIENT_LOCAL, KEEP_LAST(1)). Latency = the subscriber's take()
//     returning minus the moment before the publisher's write(); it
//     includes both sides' validate() (FNV-1a of the blob) and conversions.
//     p50 / p99 over all (packet, subscriber) pairs received (p99 is set
//     by packet 1, each reader's first sample: weights_latency_ms_p99_
//     after_first leaves it out).
//   transitions_per_s, sample_rtt_p50_ms / _p95_ms, weights_latency_ms,
//   checksum_ms: the raw topics between two forked processes:
//     transitions: one publishes batches of 32 transitions of 6 objects as
//       fast as write() returns; transitions/s = transitions received by
//       the other / (last receive - first publish).
//     sample RTT: the learner side sends a SampleRequest, the replay side
//       answers with a prepared 128-transition reply of 9 objects; p50 /
//       p95 of request -> valid reply taken.
//     weights_latency_ms: a 2 MB random blob every 100 ms, one subscriber,
//       p50 of publish -> take. checksum_ms: one fnv1a64 of 2 MB here.
//   security: with --security LEVELS (and --security-dir, the folder of
//     deploy/security/make_pki.sh), after the figures above, for "off"
//     again and then each level, in one run: the actor phase, the weights
//     phase and transitions_per_s with one role per process
//     (transport_bench_security.cc); each process's name gives its role.
//
// Usage: transport_bench --help
// Human-readable lines first; the last line is one JSON object.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "flatslide/cli.h"
#include "flatslide/transport.h"
#include "transport_bench_phases.h"

namespace flatslide::bench {
namespace {

constexpr const char* kDescription =
    "Forked processes on this host, each with its own DDS participant; what each\n"
    "figure measures: the header of bench/transport_bench.cc; last line: one JSON\n"
    "object.";

void declare(cli::Parser& p, Options& o) {
  p.option("--actor-steps", o.actor_steps, "N", "env steps per actor run, in-process and over DDS")
      .min(1);
  p.option("--packets", o.packets, "N", "default weights packets published at 10 Hz").min(1);
  p.option("--subscribers", o.subscribers, "N", "weights subscriber processes").min(1);
  p.option("--replay-transitions", o.replay_transitions, "N",
           "transitions inserted into the replay core").min(1);
  p.option("--samples", o.samples, "N", "128-transition samples drawn from it").min(1);
  p.option("--batches", o.batches, "N", "raw transitions phase: batches of 32").min(1);
  p.option("--requests", o.requests, "N", "raw sample round trips").min(1);
  p.option("--weights", o.weights, "N", "raw 2 MB weights packets at 10 Hz").min(1);
  p.option("--shared-memory", o.shared_memory, "0|1", "DDS phases also over shared memory (transport.shared_memory)");
  p.option("--security", o.security, "L,M", "DDS-Security levels measured beside off (auth, access, encrypt)");
  p.option("--security-dir", o.security_dir, "DIR", "deploy/security/make_pki.sh's folder for --security");
}

// One security level's figures: the actor, weights and transitions phases.
std::string security_level(const transport::TransportConfig& base, const std::string& level, const Options& o) {
  transport::TransportConfig c = base;
  c.security = level;
  c.security_dir = o.security_dir;
  c.topic_prefix += "_" + level;
  std::printf("-- security %s\n", level.c_str());
  const ActorResult actor = actor_phase(c, o);
  const WeightsResult weights = weights_phase(c, o);
  const double tps = transitions_phase(c, o);
  char json[512];
  std::snprintf(json, sizeof json,
                "\"%s\": {\"transitions_per_s\": %.0f, \"weights_latency_ms_p50\": %.3f, "
                "\"weights_latency_ms_p99_after_first\": %.3f, \"actor_steps_per_s_inprocess\": %.2f, "
                "\"actor_steps_per_s_dds\": %.2f, \"actor_transitions_received\": %lld}",
                level.c_str(), tps, weights.p50, weights.p99_later, actor.inprocess.steps_per_s(),
                actor.dds.steps_per_s(), static_cast<long long>(actor.received));
  return json;
}

// {"off": {...}, "auth": {...}, ...} for --security, "" without it.
std::string security_levels(const transport::TransportConfig& base, const Options& o) {
  if (o.security.empty()) return "";
  if (o.security_dir.empty()) throw std::runtime_error("transport_bench: --security needs --security-dir");
  std::string json = ", \"security\": {" + security_level(base, "off", o);
  for (const std::string& level : o.security) {
    if (level != "auth" && level != "access" && level != "encrypt") {
      throw std::runtime_error("transport_bench: --security level '" + level + "' is none of auth, access, encrypt");
    }
    json += ", " + security_level(base, level, o);
  }
  return json + "}";
}

double checksum_ms() {
  const std::string blob(2 << 20, 'x');
  const auto t0 = Clock::now();
  volatile uint64_t h = protocol::fnv1a64(blob);
  (void)h;
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int run(const Options& o) {
  ::signal(SIGPIPE, SIG_IGN);  // a dead peer shows up as a failed write
  transport::TransportConfig config;
  config.domain_id = 1 + static_cast<int>(getpid() % 232);
  config.topic_prefix = "bench" + std::to_string(getpid());
  config.shared_memory = o.shared_memory;
  const auto t0 = Clock::now();
  const ReplayCoreResult replay = replay_core_phase(o);
  const ActorResult actor = actor_phase(config, o);
  const WeightsResult weights = weights_phase(config, o);
  const RawResult raw = raw_phase(config, o);
  const double checksum = checksum_ms();
  const std::string security = security_levels(config, o);
  std::printf("fnv1a64 of 2 MB: %.3f ms; total %.1f s\n", checksum, seconds_since(t0));
  std::printf("{\"transitions_per_s\": %.0f, \"sample_rtt_p50_ms\": %.3f, \"sample_rtt_p95_ms\": %.3f, "
              "\"weights_latency_ms\": %.3f, \"checksum_ms\": %.3f, "
              "\"actor_steps_per_s_inprocess\": %.2f, \"actor_steps_per_s_dds\": %.2f, \"actor_steps\": %lld, "
              "\"actor_transitions_published\": %lld, \"actor_transitions_received\": %lld, "
              "\"weights_latency_ms_p50\": %.3f, \"weights_latency_ms_p99\": %.3f, \"weights_blob_bytes\": %zu, "
              "\"weights_subscribers\": %d, \"weights_pairs\": %lld, \"weights_latency_ms_p99_after_first\": %.3f, "
              "\"replay_insert_per_s\": %.0f, \"replay_sample_per_s\": %.0f, \"shared_memory\": %s%s}\n",
              raw.tps, raw.rtt_p50, raw.rtt_p95, raw.weights_ms, checksum, actor.inprocess.steps_per_s(),
              actor.dds.steps_per_s(), static_cast<long long>(actor.dds.steps),
              static_cast<long long>(actor.dds.transitions), static_cast<long long>(actor.received), weights.p50,
              weights.p99, weights.blob_bytes, o.subscribers, static_cast<long long>(weights.pairs), weights.p99_later,
              replay.insert_per_s, replay.sample_per_s, o.shared_memory ? "true" : "false", security.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide::bench

int main(int argc, char** argv) {
  using namespace flatslide;
  bench::Options o;
  cli::Parser p("transport_bench", bench::kDescription);
  bench::declare(p, o);
  return cli::run_main(p, argc, argv, [&] {
    try {
      return bench::run(o);
    } catch (...) {
      bench::kill_children();  // no forked process outlives a failed phase
      throw;
    }
  });
}
