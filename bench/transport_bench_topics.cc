// transport_bench's last phases: the default weights packet to several
// subscriber processes, and the raw topics between two processes
// (transport_bench_phases.h).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/per_object_td3_learner.h"
#include "flatslide/weights_codec.h"
#include "transport_bench_phases.h"

namespace flatslide::bench {

using namespace flatslide::transport;  // Node, Reader, Writer, TransportConfig

namespace {

// ---- default weights packet to several subscribers --------------------------

int weights_subscriber(const TransportConfig& config, const Options& o, int index, int from, int to) {
  Node node(config, "actor-bench" + std::to_string(index));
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
  PerObjectTd3Learner agent(PerObjectTd3Config{}, ObservationConfig{}, app.sim.workspace, app.task,
                            app.sim.primitive);
  protocol::WeightsPacket p = pack_weights(agent, 1);
  Node node(config, "learner-bench");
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

}  // namespace

TakenTransitions take_transitions(Reader<protocol::TransitionBatch>& r, int64_t expected,
                                  std::chrono::seconds idle) {
  TakenTransitions got;
  protocol::TransitionBatch b;
  auto idle_since = Clock::now();
  while (Clock::now() - idle_since < idle && got.transitions < expected) {
    if (r.take(b)) {
      got.transitions += static_cast<int64_t>(b.transitions.size());
      got.last_ns = now_ns();
      idle_since = Clock::now();
    } else {
      r.wait(std::chrono::milliseconds(20));
    }
  }
  return got;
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
  std::printf("weights (default PerObjectTd3Agent, blob %zu bytes) at 10 Hz to %d subscriber processes: p50 %.3f ms, "
              "p99 %.3f ms, max %.3f ms (packet %d) over %lld of %lld (packet, subscriber) pairs (per subscriber: %s; "
              "write failures %lld, rejected %lld); without packet 1: p50 %.3f ms, p99 %.3f ms\n",
              res.blob_bytes, o.subscribers, res.p50, res.p99, res.max, int(worst_version),
              static_cast<long long>(res.pairs),
              static_cast<long long>(res.expected), per_sub.c_str(), static_cast<long long>(failed),
              static_cast<long long>(rejected), percentile(later, 0.5), percentile(later, 0.99));
  if (failed != 0 || res.pairs == 0) throw std::runtime_error("bench: weights were not delivered");
  return res;
}

namespace {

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
  const TakenTransitions got = take_transitions(r, 32LL * o.batches, std::chrono::seconds(2));
  received = got.transitions;
  const int64_t last = got.last_ns != 0 ? got.last_ns : start;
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

}  // namespace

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

}  // namespace flatslide::bench
