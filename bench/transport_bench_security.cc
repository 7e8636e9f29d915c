// The transitions throughput phase of transport_bench with one role per
// process, so that it runs under DDS-Security's access control too (the raw
// phase's processes each play several roles): an "actor" process publishes
// batches of 32 transitions of 6 objects as fast as write() returns, a
// "replay" process takes them; transitions/s = transitions taken / (last
// take - the first write).
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "flatslide/transport.h"
#include "transport_bench_phases.h"

namespace flatslide::bench {

using namespace flatslide::transport;  // Node, TransportConfig

namespace {

int transitions_publisher(const TransportConfig& config, const Options& o, int from, int to) {
  Node node(config, "actor-bench");
  auto writer = node.transitions_writer();
  wait_until([&] { return writer.matched() > 0; }, "the replay's reader");
  send_i64(to, 1);
  recv_i64(from);  // go
  protocol::TransitionBatch batch;
  batch.transitions = make_transitions(32, 6);
  const int64_t start = now_ns();
  int64_t failed = 0;
  for (int i = 0; i < o.batches; ++i) {
    batch.sequence = static_cast<uint64_t>(i);
    if (!writer.write(batch)) ++failed;
  }
  send_doubles(to, {double(start), double(failed)});
  recv_i64(from);  // keep the writer until the reader is done
  return 0;
}

int transitions_reader(const TransportConfig& config, const Options& o, int from, int to) {
  Node node(config, "replay-bench");
  auto reader = node.transitions_reader();
  wait_until([&] { return reader.matched() > 0; }, "the actor's writer");
  send_i64(to, 1);
  recv_i64(from);  // go
  const TakenTransitions got = take_transitions(reader, 32LL * o.batches, std::chrono::seconds(3));
  send_doubles(to, {double(got.transitions), double(got.last_ns)});
  return 0;
}

}  // namespace

double transitions_phase(const TransportConfig& base, const Options& o) {
  const TransportConfig config = phase_config(base, "transitions");
  Proc reader = spawn("transitions reader", [&](int from, int to) { return transitions_reader(config, o, from, to); });
  Proc writer = spawn("transitions writer", [&](int from, int to) { return transitions_publisher(config, o, from, to); });
  recv_i64(reader.from, 60);
  recv_i64(writer.from, 60);
  send_i64(reader.to, 1);
  send_i64(writer.to, 1);
  const std::vector<double> w = recv_doubles(writer.from, 120);
  const std::vector<double> r = recv_doubles(reader.from, 120);
  send_i64(writer.to, 1);
  if ((reap(reader) | reap(writer)) != 0) throw std::runtime_error("bench: a transitions-phase process failed");
  const double tps = r[0] / (1e-9 * (r[1] - w[0]));
  std::printf("transitions (%s): %.0f of %d received, %.0f transitions/s, write failures %.0f\n",
              config.security.c_str(), r[0], 32 * o.batches, tps, w[1]);
  if (r[0] == 0) throw std::runtime_error("bench: no transitions were delivered (security " + config.security + ")");
  return tps;
}

}  // namespace flatslide::bench
