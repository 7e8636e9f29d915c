// transport_probe: publishes or reads weights over the transport, for the
// two-host (network namespace) test. Publisher: a 1 MB WeightsPacket every
// 200 ms until --seconds pass. Reader: exits 0 on the first valid sample,
// 1 when --seconds pass without one.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "flatslide/cli.h"
#include "flatslide/transport.h"

namespace {

using flatslide::transport::TransportConfig;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string mode;
  TransportConfig config;
  double seconds = 20;  // s
};

void declare(flatslide::cli::Parser& p, Args& a) {
  p.positional("MODE", a.mode, "publish: 1 MB weights every 200 ms; read: exit 0 on the first "
                               "valid sample")
      .one_of({"publish", "read"}).required();
  p.option("--domain", a.config.domain_id, "N", "the DDS domain").range(0, 232);
  p.option("--peers", a.config.peers, "A,B", "discovery by these peers' IPv4 addresses");
  p.option("--listen", a.config.listen_address, "ADDR", "this host's IPv4 address");
  p.option("--shm", a.config.shared_memory, "0|1", "shared-memory transport");
  p.option("--prefix", a.config.topic_prefix, "P", "topic prefix");
  p.option("--seconds", a.seconds, "S", "how long to publish, or to wait for a sample");
}

int publish(flatslide::transport::Node& node, double seconds) {
  auto w = node.weights_writer();
  flatslide::protocol::WeightsPacket m;
  m.architecture = "probe";
  m.blob.assign(1 << 20, 'w');
  m.checksum = flatslide::protocol::fnv1a64(m.blob);
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    ++m.version;
    if (!w.write(m)) std::cerr << "probe: " << w.last_error() << "\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return 0;
}

int read(flatslide::transport::Node& node, double seconds) {
  auto r = node.weights_reader();
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  flatslide::protocol::WeightsPacket m;
  while (Clock::now() < end) {
    if (r.take(m)) {
      std::cout << "probe: received weights v" << m.version << " (" << m.blob.size() << " bytes)\n";
      return 0;
    }
    r.wait(std::chrono::milliseconds(100));
  }
  std::cerr << "probe: no valid weights in " << seconds << " s (matched " << r.matched() << ", rejected "
            << r.rejected() << ")\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  flatslide::cli::Parser p("transport_probe",
                           "Publishes or reads weights over the transport, for the two-host test.");
  declare(p, a);
  return flatslide::cli::run_main(p, argc, argv, [&] {
    if (p.given("--peers")) a.config.discovery = "peers";
    flatslide::transport::Node node(a.config, "probe-" + a.mode);
    return a.mode == "publish" ? publish(node, a.seconds) : read(node, a.seconds);
  });
}
