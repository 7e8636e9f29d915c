// Speed of flatslide_transport between TWO PROCESSES on this host (fork;
// each process has its own Node, default transports: shared memory + UDP):
//   transitions: the child publishes batches of 32 transitions of 6 objects
//     as fast as write() returns; transitions/s = transitions received by the
//     parent / (last receive - first publish) (monotonic clock, one host).
//   sample RTT: the parent (learner) sends a SampleRequest, the child
//     (replay) answers with a prepared 128-transition reply of 9 objects;
//     p50 / p95 of request -> valid reply taken.
//   weights: the parent publishes a 2 MB WeightsPacket every 100 ms; the
//     child takes it; latency = take - the publish call (the send time rides
//     in learner_updates, ns). Includes both sides' validate() (fnv1a64 of
//     the blob, `checksum_ms`) and conversions.
// Usage: transport_bench [--batches N] [--requests N] [--weights N]
// Last line: one JSON object.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "flatslide/transport.h"

namespace flatslide::transport {
namespace {

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC: one clock for both processes

struct Options {
  int batches = 400;   // transition batches published
  int requests = 200;  // sample round trips measured (after 20 warm-up)
  int weights = 20;    // weights packets
};

int64_t now_ns() { return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count(); }

// Blocking pipe messages of one int64.
void send_i64(int fd, int64_t v) {
  if (::write(fd, &v, sizeof v) != sizeof v) throw std::runtime_error("bench: pipe write failed");
}
int64_t recv_i64(int fd) {
  int64_t v = 0;
  if (::read(fd, &v, sizeof v) != sizeof v) throw std::runtime_error("bench: pipe read failed (peer died?)");
  return v;
}
bool pipe_ready(int fd) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}

template <class F>
void wait_until(F ready, const char* what) {
  const auto end = Clock::now() + std::chrono::seconds(30);
  while (!ready()) {
    if (Clock::now() > end) throw std::runtime_error(std::string("bench: timed out waiting for ") + what);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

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

std::vector<Transition> make_transitions(int n, int objects) {
  std::mt19937_64 rng(1);
  std::vector<Transition> ts;
  for (int i = 0; i < n; ++i) ts.push_back(make_transition(rng, objects));
  return ts;
}

// The child: actor (transitions), replay (replies), weights consumer.
int child(const TransportConfig& config, const Options& o, int from_parent, int to_parent) {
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

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

double transitions_phase(Reader<protocol::TransitionBatch>& r, const Options& o, int from_child) {
  const int64_t start = recv_i64(from_child);
  protocol::TransitionBatch b;
  int64_t received = 0, last = start;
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
  std::printf("transitions: %lld of %d received\n", static_cast<long long>(received), 32 * o.batches);
  return static_cast<double>(received) / (1e-9 * static_cast<double>(last - start));
}

std::vector<double> rtt_phase(Writer<protocol::SampleRequest>& w, Reader<protocol::SampleReply>& r, int n) {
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

double weights_phase(Writer<protocol::WeightsPacket>& w, const Options& o, int from_child) {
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

double checksum_ms() {
  const std::string blob(2 << 20, 'x');
  const auto t0 = Clock::now();
  volatile uint64_t h = protocol::fnv1a64(blob);
  (void)h;
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int parent(const TransportConfig& config, const Options& o, int to_child, int from_child) {
  Node node(config, "bench-parent");
  auto transitions = node.transitions_reader();
  auto requests = node.sample_request_writer();
  auto replies = node.sample_reply_reader(1);
  auto weights = node.weights_writer();
  wait_until([&] { return transitions.matched() && requests.matched() && replies.matched() && weights.matched(); },
             "the child's endpoints");
  send_i64(to_child, 0);
  const double tps = transitions_phase(transitions, o, from_child);
  const std::vector<double> rtt = rtt_phase(requests, replies, o.requests);
  send_i64(to_child, 1);
  const double weights_ms = weights_phase(weights, o, from_child);
  std::printf("sample rtt (128 x 9 objects): p50 %.3f ms, p95 %.3f ms over %d\n", percentile(rtt, 0.5),
              percentile(rtt, 0.95), o.requests);
  std::printf("weights 2 MB publish -> take: p50 %.3f ms over %d\n", weights_ms, o.weights);
  std::printf("{\"transitions_per_s\": %.0f, \"sample_rtt_p50_ms\": %.3f, \"sample_rtt_p95_ms\": %.3f, "
              "\"weights_latency_ms\": %.3f, \"checksum_ms\": %.3f}\n",
              tps, percentile(rtt, 0.5), percentile(rtt, 0.95), weights_ms, checksum_ms());
  return 0;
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
    else throw std::invalid_argument("bench: unknown option " + a);
  }
  return true;
}

int run(const Options& o) {
  TransportConfig config;
  config.domain_id = 1 + static_cast<int>(getpid() % 232);
  config.topic_prefix = "bench" + std::to_string(getpid());
  int down[2], up[2];
  if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(stdout);
  const pid_t pid = fork();  // before any DDS entity: Fast DDS threads do not survive fork
  if (pid == 0) {
    int rc = 1;
    try {
      rc = child(config, o, down[0], up[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench child: %s\n", e.what());
    }
    _exit(rc);
  }
  int rc = parent(config, o, down[1], up[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return rc != 0 ? rc : (WIFEXITED(status) ? WEXITSTATUS(status) : 1);
}

}  // namespace
}  // namespace flatslide::transport

int main(int argc, char** argv) {
  try {
    flatslide::transport::Options o;
    if (!flatslide::transport::parse(argc, argv, o)) {
      std::printf("usage: transport_bench [--batches N (400)] [--requests N (200)] [--weights N (20)]\n"
                  "  two processes on this host; last line: one JSON object\n");
      return 0;
    }
    return flatslide::transport::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
