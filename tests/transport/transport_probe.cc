// transport_probe: publishes or reads weights over the transport, for the
// two-host (network namespace) test. Publisher: a 1 MB WeightsPacket every
// 200 ms until --seconds pass. Reader: exits 0 on the first valid sample,
// 1 when --seconds pass without one.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "flatslide/transport.h"

namespace {

using flatslide::transport::TransportConfig;
using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: transport_probe publish|read [--domain N] [--peers A,B] [--listen ADDR]\n"
    "                       [--shm 0|1] [--prefix P] [--seconds S]\n"
    "  publish: 1 MB weights every 200 ms; read: exit 0 on the first valid sample\n";

struct Args {
  std::string mode;
  TransportConfig config;
  double seconds = 20;  // s
};

bool parse(int argc, char** argv, Args& a) {
  if (argc < 2) return false;
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--domain") a.config.domain_id = std::stoi(v);
    else if (k == "--listen") a.config.listen_address = v;
    else if (k == "--shm") a.config.shared_memory = v == "1";
    else if (k == "--prefix") a.config.topic_prefix = v;
    else if (k == "--seconds") a.seconds = std::stod(v);
    else if (k == "--peers") {
      a.config.discovery = "peers";
      std::stringstream s(v);
      for (std::string p; std::getline(s, p, ',');) a.config.peers.push_back(p);
    } else {
      return false;
    }
  }
  return a.mode == "publish" || a.mode == "read";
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
  if (argc > 1 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::cout << kUsage;
    return 0;
  }
  Args a;
  if (!parse(argc, argv, a)) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    flatslide::transport::Node node(a.config, "probe-" + a.mode);
    return a.mode == "publish" ? publish(node, a.seconds) : read(node, a.seconds);
  } catch (const std::exception& e) {
    std::cerr << "probe: " << e.what() << "\n";
    return 1;
  }
}
