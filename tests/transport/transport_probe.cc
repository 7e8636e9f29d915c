// transport_probe: publishes or reads weights (or transitions) over the
// transport, for the two-host (network namespace) test and the security
// test. Publisher: a 1 MB WeightsPacket (or a batch of 8 transitions) every
// 200 ms until --seconds pass. Reader: exits 0 on the first valid sample,
// 1 when --seconds pass without one. --name is the participant's name, whose
// leading letters are its security role (transport.h role_of).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "flatslide/cli.h"
#include "flatslide/transport.h"
#include "test_util.h"

namespace {

using flatslide::transport::TransportConfig;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string mode;
  std::string name;  // "" = probe-MODE
  TransportConfig config;
  double seconds = 20;  // s
};

void declare(flatslide::cli::Parser& p, Args& a) {
  p.positional("MODE", a.mode, "publish: 1 MB weights every 200 ms; read: exit 0 on the first "
                               "valid sample")
      .one_of({"publish", "read", "publish-transitions", "read-transitions"}).required();
  p.option("--name", a.name, "NAME", "participant name (its security role: actor0, learner0, ...)")
      .shows_default("probe-MODE");
  p.option("--security", a.config.security, "LEVEL", "DDS-Security: off, auth, access, encrypt")
      .one_of({"off", "auth", "access", "encrypt"});
  p.option("--security-dir", a.config.security_dir, "DIR", "deploy/security/make_pki.sh's folder");
  p.option("--domain", a.config.domain_id, "N", "the DDS domain").range(0, 232);
  p.option("--peers", a.config.peers, "A,B", "discovery by these peers' IPv4 addresses");
  p.option("--server", a.config.server, "IP:PORT",
           "discovery through the server `fastdds discovery -i 0 -l IP -p PORT`");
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

int publish_transitions(flatslide::transport::Node& node, double seconds) {
  auto w = node.transitions_writer();
  std::mt19937_64 rng(5);
  flatslide::protocol::TransitionBatch b = flatslide::transport::test::random_batch(rng, 8, 3);
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    ++b.sequence;
    if (!w.write(b)) std::cerr << "probe: " << w.last_error() << "\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return 0;
}

int read_transitions(flatslide::transport::Node& node, double seconds) {
  auto r = node.transitions_reader();
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  flatslide::protocol::TransitionBatch b;
  while (Clock::now() < end) {
    if (r.take(b)) {
      std::cout << "probe: received " << b.transitions.size() << " transitions\n";
      return 0;
    }
    r.wait(std::chrono::milliseconds(100));
  }
  std::cerr << "probe: no valid transitions in " << seconds << " s (matched " << r.matched()
            << ", rejected " << r.rejected() << ")\n";
  return 1;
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
    if (p.given("--server")) a.config.discovery = "server";
    flatslide::transport::Node node(a.config, a.name.empty() ? "probe-" + a.mode : a.name);
    if (a.mode == "publish") return publish(node, a.seconds);
    if (a.mode == "publish-transitions") return publish_transitions(node, a.seconds);
    if (a.mode == "read-transitions") return read_transitions(node, a.seconds);
    return read(node, a.seconds);
  });
}
