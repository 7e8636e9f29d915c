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
//     (pack_weights of an OursAgent built like the learner's default:
//     ObservationBuilder(ObservationConfig{}, workspace, task).object_dim(),
//     OursConfig{}, app.sim.primitive; blob size printed) published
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
//
// Usage: transport_bench [--help] [options]   (see usage() below)
// Human-readable lines first; the last line is one JSON object.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "flatslide/actor.h"
#include "flatslide/app_config.h"
#include "flatslide/observation.h"
#include "flatslide/ours_agent.h"
#include "flatslide/replay_service.h"
#include "flatslide/transport.h"
#include "flatslide/weights_codec.h"
#include "transport_bench_proc.h"

namespace flatslide::transport {
namespace {

using namespace flatslide::bench;  // Clock, Proc, spawn, pipes (transport_bench_proc.h)

struct Options {
  int batches = 400;        // raw transitions phase: batches published
  int requests = 200;       // sample round trips measured (after 20 warm-up)
  int weights = 20;         // raw 2 MB weights packets
  int actor_steps = 1000;   // env steps of each actor run (in-process, DDS)
  int packets = 50;         // default weights packets at 10 Hz
  int subscribers = 4;      // weights subscriber processes
  int replay_transitions = 200000;  // transitions inserted into the replay core
  int samples = 2000;       // 128-transition sample() calls on the replay core
};

void usage() {
  std::printf(
      "usage: transport_bench [options]\n"
      "  --actor-steps N         env steps per actor run, in-process and over DDS (1000)\n"
      "  --packets N             default weights packets published at 10 Hz (50)\n"
      "  --subscribers N         weights subscriber processes (4)\n"
      "  --replay-transitions N  transitions inserted into the replay core (200000)\n"
      "  --samples N             128-transition samples drawn from it (2000)\n"
      "  --batches N             raw transitions phase: batches of 32 (400)\n"
      "  --requests N            raw sample round trips (200)\n"
      "  --weights N             raw 2 MB weights packets at 10 Hz (20)\n"
      "  forked processes on this host, each with its own DDS participant;\n"
      "  what each figure measures: the header of bench/transport_bench.cc;\n"
      "  last line: one JSON object\n");
}

int64_t now_ns() { return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count(); }
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

TransportConfig phase_config(const TransportConfig& base, const std::string& phase) {
  TransportConfig c = base;
  c.topic_prefix += "_" + phase;
  return c;
}

// ---- synthetic transitions -------------------------------------------------

Transition make_transition(std::mt19937_64& rng, int objects) {
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Transition t;
  for (int i = 0; i < objects; ++i) {
    ObjectRecord o;
    o.pose = {u(rng), u(rng), 3 * u(rng)};
    o.z = 0.007;
    o.target = i == 0;
    t.state.objects.push_back(o);
  }
  t.next = t.state;
  t.action.chosen = {0, 0.1, u(rng)};
  t.reward.total = t.reward.sparse = -1;
  t.n_step_return = -1;
  t.discount = 0.99;
  return t;
}

std::vector<Transition> make_transitions(int n, int objects, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::vector<Transition> ts;
  for (int i = 0; i < n; ++i) ts.push_back(make_transition(rng, objects));
  return ts;
}

// ---- replay core, in-process -----------------------------------------------

struct ReplayCoreResult {
  double insert_per_s = 0, sample_per_s = 0;
  int64_t inserted = 0, sampled = 0;
};

ReplayCoreResult replay_core_phase(const Options& o) {
  ReplayConfig rc;
  rc.capacity_transitions = 200000;
  rc.samples_per_insert = 0;  // no ratio: inserts never wait for samples
  ReplayService service(rc, ReplayServiceConfig{});
  // 64 distinct batches of 32 x 6 objects, cycled (new sequence numbers).
  std::vector<protocol::TransitionBatch> pool(64);
  for (size_t i = 0; i < pool.size(); ++i) {
    pool[i].actor_id = 0;
    pool[i].incarnation = 1;
    pool[i].transitions = make_transitions(32, 6, 100 + i);
  }
  ReplayCoreResult r;
  double receive_s = 0, drain_s = 0;
  const int64_t n_batches = (static_cast<int64_t>(o.replay_transitions) + 31) / 32;
  auto t0 = Clock::now();
  for (int64_t i = 0; i < n_batches; ++i) {
    protocol::TransitionBatch& b = pool[static_cast<size_t>(i) % pool.size()];
    b.sequence = static_cast<uint64_t>(i);
    const auto a = Clock::now();
    const std::string note = service.receive(b);
    if (!note.empty()) throw std::runtime_error("bench: replay core: " + note);
    const auto m = Clock::now();
    r.inserted += static_cast<int64_t>(service.drain());
    receive_s += std::chrono::duration<double>(m - a).count();
    drain_s += std::chrono::duration<double>(Clock::now() - m).count();
  }
  r.insert_per_s = static_cast<double>(r.inserted) / seconds_since(t0);
  const protocol::ReplayFigures f = service.figures();
  if (f.inserts != r.inserted || f.pending != 0 || f.rejected_transitions != 0) {
    throw std::runtime_error("bench: replay core inserted " + std::to_string(f.inserts) + " of " +
                             std::to_string(r.inserted));
  }
  protocol::SampleRequest req{1, 0, 128};
  t0 = Clock::now();
  for (int i = 0; i < o.samples; ++i) {
    req.request_id = static_cast<uint64_t>(i) + 1;
    const protocol::SampleReply reply = service.sample(req);
    if (reply.status != protocol::SampleStatus::kOk) throw std::runtime_error("bench: replay core refused a sample");
    r.sampled += static_cast<int64_t>(reply.transitions.size());
  }
  r.sample_per_s = static_cast<double>(r.sampled) / seconds_since(t0);
  std::printf("replay core (no DDS): receive+drain %lld transitions (6 objects, batches of 32) at %.0f/s "
              "(receive %.2f us, drain %.2f us per transition); sample %d x 128 at %.0f transitions/s "
              "(train buffer %llu)\n",
              static_cast<long long>(r.inserted), r.insert_per_s, 1e6 * receive_s / double(r.inserted),
              1e6 * drain_s / double(r.inserted), o.samples, r.sample_per_s,
              static_cast<unsigned long long>(f.train_size));
  return r;
}

// ---- actor: in-process and over DDS ----------------------------------------

ActorConfig bench_actor_config() {
  ActorConfig c;
  c.id = 0;
  c.curriculum = false;
  c.objects = 3;
  c.targets = 1;
  return c;
}

ReplayConfig actor_replay_config(const ActorModel& model) {
  ReplayConfig rc = model.replay;
  rc.samples_per_insert = 0;  // nobody samples here: every received transition is inserted
  return rc;
}

struct ActorRun {
  int64_t steps = 0, transitions = 0, batches = 0, episodes = 0;
  double seconds = 0;
  double steps_per_s() const { return static_cast<double>(steps) / seconds; }
};

constexpr int kChunkSteps = 100;  // the two actor runs alternate in chunks of this many steps

// The in-process actor: batches straight into a ReplayService here.
struct InProcessActor {
  ActorModel model{};
  ActorCore actor;
  ReplayService service;
  ActorRun r;
  protocol::TransitionBatch b;
  protocol::EpisodeResult e;

  explicit InProcessActor(const AppConfig& app)
      : actor(app, bench_actor_config(), model, /*incarnation=*/1),
        service(actor_replay_config(model), ReplayServiceConfig{}) {}

  void run_chunk(int steps) {
    const auto t0 = Clock::now();
    for (int i = 0; i < steps; ++i) {
      actor.step();
      while (actor.take_batch(b)) {
        const std::string note = service.receive(b);
        if (!note.empty()) throw std::runtime_error("bench: in-process replay: " + note);
        service.drain();
        r.transitions += static_cast<int64_t>(b.transitions.size());
        ++r.batches;
      }
      while (actor.take_episode(e)) ++r.episodes;
    }
    r.seconds += seconds_since(t0);
    r.steps = actor.env_steps();
  }
};

// The forked actor: waits for the replay, then runs the chunks the driver
// asks for (a step count; 0 ends), answering each with its seconds.
int dds_actor(const AppConfig& app, const TransportConfig& config, int from, int to) {
  ActorCore actor(app, bench_actor_config(), ActorModel{}, /*incarnation=*/1);
  Node node(config, "bench-actor");
  auto transitions = node.transitions_writer();
  auto episodes = node.episodes_writer();
  wait_until([&] { return transitions.matched() > 0 && episodes.matched() > 0; }, "the replay's readers");
  send_i64(to, 1);  // matched
  ActorRun r;
  int64_t failed = 0, last_write_ns = 0;
  protocol::TransitionBatch b;
  protocol::EpisodeResult e;
  for (int64_t steps; (steps = recv_i64(from)) > 0;) {
    const auto t0 = Clock::now();
    for (int64_t i = 0; i < steps; ++i) {
      actor.step();
      while (actor.take_batch(b)) {
        last_write_ns = now_ns();
        if (transitions.write(b)) {
          r.transitions += static_cast<int64_t>(b.transitions.size());
          ++r.batches;
        } else {
          ++failed;
          std::fprintf(stderr, "bench actor: %s\n", transitions.last_error().c_str());
        }
      }
      while (actor.take_episode(e)) {
        last_write_ns = now_ns();
        if (episodes.write(e)) ++r.episodes;
        else ++failed;
      }
    }
    const double seconds = seconds_since(t0);
    r.seconds += seconds;
    send_doubles(to, {seconds});
  }
  r.steps = actor.env_steps();
  send_doubles(to, {double(r.steps), r.seconds, double(r.transitions), double(r.batches), double(r.episodes),
                    double(failed), double(last_write_ns)});
  recv_i64(from);  // the replay has what it will get: keep the writers until then
  return 0;
}

// The forked replay: a ReplayService fed by the transport readers, nothing else.
int dds_replay(const ActorModel& model, const TransportConfig& config, int from, int to) {
  Node node(config, "bench-replay");
  auto transitions = node.transitions_reader();
  auto episodes = node.episodes_reader();
  ReplayService service(actor_replay_config(model), ReplayServiceConfig{});
  wait_until([&] { return transitions.matched() > 0 && episodes.matched() > 0; }, "the actor's writers");
  send_i64(to, 1);
  int64_t n_transitions = 0, n_batches = 0, n_episodes = 0, notes = 0;
  int64_t last_ns = 0;
  bool expected_known = false;
  std::vector<double> expected;
  Clock::time_point deadline;
  protocol::TransitionBatch b;
  protocol::EpisodeResult e;
  for (;;) {
    bool any = false;
    while (transitions.take(b)) {
      if (!service.receive(b).empty()) ++notes;
      service.drain();
      n_transitions += static_cast<int64_t>(b.transitions.size());
      ++n_batches;
      last_ns = now_ns();
      any = true;
    }
    while (episodes.take(e)) {
      ++n_episodes;
      last_ns = std::max(last_ns, now_ns());
      any = true;
    }
    if (!expected_known && pipe_ready(from)) {
      expected = recv_doubles(from);  // transitions, batches, episodes published
      expected_known = true;
      deadline = Clock::now() + std::chrono::seconds(10);
    }
    if (expected_known) {
      if (n_transitions >= int64_t(expected[0]) && n_batches >= int64_t(expected[1]) &&
          n_episodes >= int64_t(expected[2])) {
        break;
      }
      if (Clock::now() > deadline) break;  // reported as a mismatch
    }
    if (!any) transitions.wait(std::chrono::milliseconds(10));
  }
  const protocol::ReplayFigures f = service.figures();
  send_doubles(to, {double(n_transitions), double(n_batches), double(n_episodes), double(f.inserts),
                    double(f.lost_batches), double(f.duplicate_batches), double(f.rejected_transitions),
                    double(transitions.rejected() + episodes.rejected()), double(last_ns), double(notes)});
  return 0;
}

struct ActorResult {
  ActorRun inprocess, dds;
  int64_t received = 0;
  double delivery_ms = 0;  // last receipt in the replay - the actor's last write()
};

ActorResult actor_phase(const TransportConfig& base, const Options& o) {
  const AppConfig app = load_app_config(default_app_config_path());
  const TransportConfig config = phase_config(base, "actor");
  const ActorModel model{};
  Proc replay = spawn("replay", [&](int from, int to) { return dds_replay(model, config, from, to); });
  Proc actor = spawn("actor", [&](int from, int to) { return dds_actor(app, config, from, to); });
  InProcessActor local(app);  // after the forks: the children need not copy it
  recv_i64(replay.from, 60);
  recv_i64(actor.from, 60);
  // Alternate chunks, so both runs see the same load from other processes;
  // who goes first alternates too (ABBA): the second of a pair runs the same
  // code and episodes right after the first (shared library text, warm
  // caches and branch predictors) and measured up to 10% faster.
  for (int done = 0, k = 0; done < o.actor_steps; done += kChunkSteps, ++k) {
    const int n = std::min(kChunkSteps, o.actor_steps - done);
    if (k % 2 == 0) local.run_chunk(n);
    send_i64(actor.to, n);
    recv_doubles(actor.from);
    if (k % 2 == 1) local.run_chunk(n);
  }
  send_i64(actor.to, 0);
  const std::vector<double> a = recv_doubles(actor.from);
  send_doubles(replay.to, {a[2], a[3], a[4]});
  const std::vector<double> r = recv_doubles(replay.from, 60);
  send_i64(actor.to, 1);  // done
  const int rc_a = reap(actor), rc_r = reap(replay);
  if (rc_a != 0 || rc_r != 0) throw std::runtime_error("bench: an actor-phase process failed");
  if (local.service.figures().inserts != local.r.transitions) {
    throw std::runtime_error("bench: the in-process replay lost transitions");
  }

  ActorResult res;
  res.inprocess = local.r;
  std::printf("actor in-process (3 objects, 1 target, random policy) -> replay core: %lld steps in %.2f s = "
              "%.1f steps/s; %lld transitions in %lld batches, %lld episodes\n",
              static_cast<long long>(res.inprocess.steps), res.inprocess.seconds, res.inprocess.steps_per_s(),
              static_cast<long long>(res.inprocess.transitions), static_cast<long long>(res.inprocess.batches),
              static_cast<long long>(res.inprocess.episodes));
  res.dds.steps = int64_t(a[0]);
  res.dds.seconds = a[1];
  res.dds.transitions = int64_t(a[2]);
  res.dds.batches = int64_t(a[3]);
  res.dds.episodes = int64_t(a[4]);
  res.received = int64_t(r[0]);
  res.delivery_ms = 1e-6 * (r[8] - a[6]);
  std::printf("actor over DDS -> replay process: %lld steps in %.2f s = %.1f steps/s (%.2f x in-process); "
              "%lld write failures\n",
              static_cast<long long>(res.dds.steps), res.dds.seconds, res.dds.steps_per_s(),
              res.dds.steps_per_s() / res.inprocess.steps_per_s(), static_cast<long long>(a[5]));
  std::printf("  published %lld transitions in %lld batches, %lld episodes; the replay process received %lld "
              "transitions in %lld batches, %lld episodes, inserted %lld (lost batches %lld, duplicates %lld, "
              "rejected %lld + %lld by the readers); last receipt %.2f ms after the actor's last write\n",
              static_cast<long long>(res.dds.transitions), static_cast<long long>(res.dds.batches),
              static_cast<long long>(res.dds.episodes), static_cast<long long>(r[0]),
              static_cast<long long>(r[1]), static_cast<long long>(r[2]), static_cast<long long>(r[3]),
              static_cast<long long>(r[4]), static_cast<long long>(r[5]), static_cast<long long>(r[6]),
              static_cast<long long>(r[7]), res.delivery_ms);
  const bool same_run = res.dds.transitions == res.inprocess.transitions &&
                        res.dds.episodes == res.inprocess.episodes && res.dds.steps == res.inprocess.steps;
  std::printf("  same episodes in both runs (same seeds): %s\n", same_run ? "yes" : "NO");
  if (r[0] != a[2] || r[1] != a[3] || r[2] != a[4] || r[3] != a[2] || r[4] != 0 || r[5] != 0 || r[6] != 0 ||
      r[7] != 0 || a[5] != 0) {
    throw std::runtime_error("bench: the replay process did not receive exactly what the actor published");
  }
  return res;
}

// ---- default weights packet to several subscribers --------------------------

struct WeightsResult {
  size_t blob_bytes = 0;
  int64_t pairs = 0, expected = 0;
  double p50 = 0, p99 = 0, max = 0, p99_later = 0;
};

int weights_subscriber(const TransportConfig& config, const Options& o, int index, int from, int to) {
  Node node(config, "bench-sub" + std::to_string(index));
  auto reader = node.weights_reader();
  wait_until([&] { return reader.matched() > 0; }, "the weights writer");
  send_i64(to, 1);
  std::vector<double> latency;  // (version, ms) per packet taken
  std::vector<bool> seen(static_cast<size_t>(o.packets) + 1, false);
  protocol::WeightsPacket p;
  bool done = false;
  Clock::time_point deadline;
  while (static_cast<int>(latency.size()) < 2 * o.packets) {
    if (reader.take(p)) {
      const int64_t t = now_ns();
      if (p.version >= 1 && p.version <= static_cast<uint64_t>(o.packets) && !seen[p.version]) {
        seen[p.version] = true;
        latency.push_back(static_cast<double>(p.version));
        latency.push_back(1e-6 * static_cast<double>(t - p.learner_updates));
      }
      continue;
    }
    if (!done && pipe_ready(from)) {
      recv_i64(from);  // the publisher is done
      done = true;
      deadline = Clock::now() + std::chrono::seconds(5);
    }
    if (done && Clock::now() > deadline) break;
    reader.wait(std::chrono::milliseconds(20));
  }
  latency.push_back(static_cast<double>(reader.rejected()));  // last: samples the reader refused
  send_doubles(to, latency);
  recv_i64(from);  // every subscriber is done: leave together
  return 0;
}

int weights_publisher(const TransportConfig& config, const Options& o, int from, int to) {
  const AppConfig app = load_app_config(default_app_config_path());
  const ObservationBuilder obs(ObservationConfig{}, app.sim.workspace, app.task);
  OursAgent agent(obs.object_dim(), OursConfig{}, app.sim.primitive);
  protocol::WeightsPacket p = pack_weights(agent, 1);
  Node node(config, "bench-weights");
  auto writer = node.weights_writer();
  wait_until([&] { return writer.matched() >= o.subscribers; }, "the weights subscribers");
  send_i64(to, static_cast<int64_t>(p.blob.size()));
  recv_i64(from);  // go
  int64_t failed = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < o.packets; ++i) {
    std::this_thread::sleep_until(t0 + std::chrono::milliseconds(100) * i);
    p.version = static_cast<uint64_t>(i) + 1;
    p.learner_updates = now_ns();  // the send time rides in learner_updates (not in the checksum)
    if (!writer.write(p)) {
      ++failed;
      std::fprintf(stderr, "bench weights: %s\n", writer.last_error().c_str());
    }
  }
  send_i64(to, failed);
  recv_i64(from);  // keep the writer until the subscribers are done
  return 0;
}

WeightsResult weights_phase(const TransportConfig& base, const Options& o) {
  const TransportConfig config = phase_config(base, "weights");
  std::vector<Proc> subs;
  for (int i = 0; i < o.subscribers; ++i) {
    subs.push_back(spawn("subscriber " + std::to_string(i),
                         [&, i](int from, int to) { return weights_subscriber(config, o, i, from, to); }));
  }
  Proc pub = spawn("weights publisher", [&](int from, int to) { return weights_publisher(config, o, from, to); });
  WeightsResult res;
  for (Proc& s : subs) recv_i64(s.from, 60);
  res.blob_bytes = static_cast<size_t>(recv_i64(pub.from, 60));
  send_i64(pub.to, 1);
  const int64_t failed = recv_i64(pub.from, 60 + o.packets);
  for (Proc& s : subs) send_i64(s.to, 1);
  std::vector<double> all, later;  // later: without packet 1 (the first sample a reader gets)
  double worst = -1, worst_version = 0;
  std::string per_sub;
  int64_t rejected = 0;
  for (Proc& s : subs) {
    std::vector<double> l = recv_doubles(s.from, 60);
    rejected += int64_t(l.back());
    l.pop_back();
    if (!per_sub.empty()) per_sub += ' ';
    per_sub += std::to_string(l.size() / 2);
    for (size_t k = 0; k + 1 < l.size(); k += 2) {
      all.push_back(l[k + 1]);
      if (l[k] != 1) later.push_back(l[k + 1]);
      if (l[k + 1] > worst) worst = l[k + 1], worst_version = l[k];
    }
  }
  for (Proc& s : subs) send_i64(s.to, 1);
  send_i64(pub.to, 1);
  int bad = reap(pub);
  for (Proc& s : subs) bad |= reap(s);
  if (bad != 0) throw std::runtime_error("bench: a weights-phase process failed");
  res.pairs = static_cast<int64_t>(all.size());
  res.expected = static_cast<int64_t>(o.packets) * o.subscribers;
  res.p50 = percentile(all, 0.5);
  res.p99 = percentile(all, 0.99);
  res.max = worst;
  res.p99_later = percentile(later, 0.99);
  std::printf("weights (default OursAgent, blob %zu bytes) at 10 Hz to %d subscriber processes: p50 %.3f ms, "
              "p99 %.3f ms, max %.3f ms (packet %d) over %lld of %lld (packet, subscriber) pairs (per subscriber: %s; "
              "write failures %lld, rejected %lld); without packet 1: p50 %.3f ms, p99 %.3f ms\n",
              res.blob_bytes, o.subscribers, res.p50, res.p99, res.max, int(worst_version),
              static_cast<long long>(res.pairs),
              static_cast<long long>(res.expected), per_sub.c_str(), static_cast<long long>(failed),
              static_cast<long long>(rejected), percentile(later, 0.5), percentile(later, 0.99));
  if (failed != 0 || res.pairs == 0) throw std::runtime_error("bench: weights were not delivered");
  return res;
}

// ---- raw topics between two processes ---------------------------------------

// The replay / actor side of the raw phases.
int raw_child(const TransportConfig& config, const Options& o, int from_parent, int to_parent) {
  Node node(config, "bench-child");
  auto transitions = node.transitions_writer();
  auto requests = node.sample_request_reader();
  auto replies = node.sample_reply_writer(1);
  auto weights = node.weights_reader();
  wait_until([&] { return transitions.matched() && requests.matched() && replies.matched() && weights.matched(); },
             "the parent's endpoints");
  recv_i64(from_parent);  // parent matched too
  protocol::TransitionBatch batch;
  batch.transitions = make_transitions(32, 6);
  send_i64(to_parent, now_ns());
  for (int i = 0; i < o.batches; ++i) {
    batch.sequence = static_cast<uint64_t>(i);
    if (!transitions.write(batch)) std::fprintf(stderr, "bench: %s\n", transitions.last_error().c_str());
  }
  protocol::SampleReply reply;
  reply.learner_id = 1;
  reply.status = protocol::SampleStatus::kOk;
  reply.transitions = make_transitions(128, 9);
  protocol::SampleRequest request;
  while (!pipe_ready(from_parent)) {
    if (!requests.wait(std::chrono::milliseconds(50)) || !requests.take(request)) continue;
    reply.request_id = request.request_id;
    replies.write(reply);
  }
  recv_i64(from_parent);  // weights phase
  std::vector<double> latencies;
  protocol::WeightsPacket packet;
  while (static_cast<int>(latencies.size()) < o.weights) {
    if (weights.take(packet)) latencies.push_back(1e-6 * static_cast<double>(now_ns() - packet.learner_updates));
    else weights.wait(std::chrono::milliseconds(50));
  }
  std::sort(latencies.begin(), latencies.end());
  send_i64(to_parent, static_cast<int64_t>(1e3 * latencies[latencies.size() / 2]));  // us
  return 0;
}

double raw_transitions(Reader<protocol::TransitionBatch>& r, const Options& o, int from_child, int64_t& received) {
  const int64_t start = recv_i64(from_child);
  protocol::TransitionBatch b;
  int64_t last = start;
  received = 0;
  auto idle_since = Clock::now();
  while (Clock::now() - idle_since < std::chrono::seconds(2) && received < 32LL * o.batches) {
    if (r.take(b)) {
      received += static_cast<int64_t>(b.transitions.size());
      last = now_ns();
      idle_since = Clock::now();
    } else {
      r.wait(std::chrono::milliseconds(20));
    }
  }
  return static_cast<double>(received) / (1e-9 * static_cast<double>(last - start));
}

std::vector<double> raw_rtt(Writer<protocol::SampleRequest>& w, Reader<protocol::SampleReply>& r, int n) {
  std::vector<double> rtt;
  protocol::SampleReply reply;
  for (int i = 0; i < n + 20; ++i) {
    const auto t0 = Clock::now();
    const uint64_t id = static_cast<uint64_t>(i) + 1;
    if (!w.write({1, id, 128})) throw std::runtime_error("bench: " + w.last_error());
    const auto end = t0 + std::chrono::seconds(10);
    while (!(r.take(reply) && reply.request_id == id)) {
      if (Clock::now() > end) throw std::runtime_error("bench: no sample reply within 10 s");
      r.wait(std::chrono::milliseconds(10));
    }
    if (i >= 20) rtt.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return rtt;
}

double raw_weights(Writer<protocol::WeightsPacket>& w, const Options& o, int from_child) {
  protocol::WeightsPacket p;
  p.architecture = "bench";
  p.blob.resize(2 << 20);  // 2 MB
  std::mt19937_64 rng(3);
  for (char& c : p.blob) c = static_cast<char>(rng());
  p.checksum = protocol::fnv1a64(p.blob);
  for (int i = 0; i < o.weights; ++i) {
    p.version = static_cast<uint64_t>(i) + 1;
    p.learner_updates = now_ns();
    if (!w.write(p)) throw std::runtime_error("bench: " + w.last_error());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return 1e-3 * static_cast<double>(recv_i64(from_child));
}

// The learner side of the raw phases; sends {transitions/s, received,
// rtt p50, rtt p95, weights ms} to the driver.
int raw_parent(const TransportConfig& config, const Options& o, int to_child, int from_child, int to_driver) {
  Node node(config, "bench-parent");
  auto transitions = node.transitions_reader();
  auto requests = node.sample_request_writer();
  auto replies = node.sample_reply_reader(1);
  auto weights = node.weights_writer();
  wait_until([&] { return transitions.matched() && requests.matched() && replies.matched() && weights.matched(); },
             "the child's endpoints");
  send_i64(to_child, 0);
  int64_t received = 0;
  const double tps = raw_transitions(transitions, o, from_child, received);
  const std::vector<double> rtt = raw_rtt(requests, replies, o.requests);
  send_i64(to_child, 1);
  const double weights_ms = raw_weights(weights, o, from_child);
  send_doubles(to_driver, {tps, double(received), percentile(rtt, 0.5), percentile(rtt, 0.95), weights_ms});
  return 0;
}

struct RawResult {
  double tps = 0, rtt_p50 = 0, rtt_p95 = 0, weights_ms = 0;
};

RawResult raw_phase(const TransportConfig& base, const Options& o) {
  const TransportConfig config = phase_config(base, "raw");
  // Two processes joined by their own pipes, made here before either forks.
  int down[2], up[2];
  if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error("bench: pipe failed");
  Proc child = spawn("raw child", [&](int, int) {
    ::close(down[1]);
    ::close(up[0]);
    return raw_child(config, o, down[0], up[1]);
  });
  Proc parent = spawn("raw parent", [&](int, int to_driver) {
    ::close(down[0]);
    ::close(up[1]);
    return raw_parent(config, o, down[1], up[0], to_driver);
  });
  for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
  const std::vector<double> v = recv_doubles(parent.from);
  if ((reap(parent) | reap(child)) != 0) throw std::runtime_error("bench: a raw-phase process failed");
  std::printf("raw transitions: %lld of %d received, %.0f transitions/s\n", static_cast<long long>(v[1]),
              32 * o.batches, v[0]);
  std::printf("raw sample rtt (128 x 9 objects): p50 %.3f ms, p95 %.3f ms over %d\n", v[2], v[3], o.requests);
  std::printf("raw weights 2 MB publish -> take: p50 %.3f ms over %d\n", v[4], o.weights);
  return {v[0], v[2], v[3], v[4]};
}

double checksum_ms() {
  const std::string blob(2 << 20, 'x');
  const auto t0 = Clock::now();
  volatile uint64_t h = protocol::fnv1a64(blob);
  (void)h;
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return false;
    if (i + 1 >= argc) throw std::invalid_argument("bench: " + a + " needs a value");
    const int v = std::stoi(argv[++i]);
    if (v < 1) throw std::invalid_argument("bench: " + a + " must be at least 1");
    if (a == "--batches") o.batches = v;
    else if (a == "--requests") o.requests = v;
    else if (a == "--weights") o.weights = v;
    else if (a == "--actor-steps") o.actor_steps = v;
    else if (a == "--packets") o.packets = v;
    else if (a == "--subscribers") o.subscribers = v;
    else if (a == "--replay-transitions") o.replay_transitions = v;
    else if (a == "--samples") o.samples = v;
    else throw std::invalid_argument("bench: unknown option " + a);
  }
  return true;
}

int run(const Options& o) {
  ::signal(SIGPIPE, SIG_IGN);  // a dead peer shows up as a failed write
  TransportConfig config;
  config.domain_id = 1 + static_cast<int>(getpid() % 232);
  config.topic_prefix = "bench" + std::to_string(getpid());
  const auto t0 = Clock::now();
  const ReplayCoreResult replay = replay_core_phase(o);
  const ActorResult actor = actor_phase(config, o);
  const WeightsResult weights = weights_phase(config, o);
  const RawResult raw = raw_phase(config, o);
  const double checksum = checksum_ms();
  std::printf("fnv1a64 of 2 MB: %.3f ms; total %.1f s\n", checksum, seconds_since(t0));
  std::printf("{\"transitions_per_s\": %.0f, \"sample_rtt_p50_ms\": %.3f, \"sample_rtt_p95_ms\": %.3f, "
              "\"weights_latency_ms\": %.3f, \"checksum_ms\": %.3f, "
              "\"actor_steps_per_s_inprocess\": %.2f, \"actor_steps_per_s_dds\": %.2f, \"actor_steps\": %lld, "
              "\"actor_transitions_published\": %lld, \"actor_transitions_received\": %lld, "
              "\"weights_latency_ms_p50\": %.3f, \"weights_latency_ms_p99\": %.3f, \"weights_blob_bytes\": %zu, "
              "\"weights_subscribers\": %d, \"weights_pairs\": %lld, \"weights_latency_ms_p99_after_first\": %.3f, "
              "\"replay_insert_per_s\": %.0f, \"replay_sample_per_s\": %.0f}\n",
              raw.tps, raw.rtt_p50, raw.rtt_p95, raw.weights_ms, checksum, actor.inprocess.steps_per_s(),
              actor.dds.steps_per_s(), static_cast<long long>(actor.dds.steps),
              static_cast<long long>(actor.dds.transitions), static_cast<long long>(actor.received), weights.p50,
              weights.p99, weights.blob_bytes, o.subscribers, static_cast<long long>(weights.pairs), weights.p99_later,
              replay.insert_per_s, replay.sample_per_s);
  return 0;
}

}  // namespace
}  // namespace flatslide::transport

int main(int argc, char** argv) {
  try {
    flatslide::transport::Options o;
    if (!flatslide::transport::parse(argc, argv, o)) {
      flatslide::transport::usage();
      return 0;
    }
    return flatslide::transport::run(o);
  } catch (const std::exception& e) {
    flatslide::transport::kill_children();
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
