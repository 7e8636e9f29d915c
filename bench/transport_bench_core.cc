// transport_bench's first phases: the replay core alone and the actor,
// in-process and over DDS (transport_bench_phases.h).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatslide/actor.h"
#include "flatslide/app_config.h"
#include "flatslide/replay_service.h"
#include "transport_bench_phases.h"

namespace flatslide::bench {

using namespace flatslide::transport;  // Node, Reader, Writer, TransportConfig

int64_t now_ns() { return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count(); }
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

TransportConfig phase_config(const TransportConfig& base, const std::string& phase) {
  TransportConfig c = base;
  c.topic_prefix += "_" + phase;
  return c;
}

namespace {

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

}  // namespace

std::vector<Transition> make_transitions(int n, int objects, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Transition> ts;
  for (int i = 0; i < n; ++i) ts.push_back(make_transition(rng, objects));
  return ts;
}

// ---- replay core, in-process -----------------------------------------------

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

namespace {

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

// The default agent (the paper's method, default networks and observation).
std::unique_ptr<Agent> default_agent(const AppConfig& app) {
  return make_agent(AgentConfig{}, ObservationConfig{}, app.sim.workspace, app.task,
                    app.sim.primitive);
}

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
      : actor(app, bench_actor_config(), model, default_agent(app), /*incarnation=*/1),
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
  ActorCore actor(app, bench_actor_config(), ActorModel{}, default_agent(app), /*incarnation=*/1);
  Node node(config, "actor-bench");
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
  Node node(config, "replay-bench");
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

}  // namespace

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

}  // namespace flatslide::bench
