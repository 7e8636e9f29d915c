#include "flatslide/process.h"

#include "flatslide/cli.h"

#include <csignal>
#include <cstdio>
#include <ctime>
#include <random>

namespace flatslide {

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool stop_requested() { return g_stop != 0; }
void request_stop() { g_stop = 1; }

uint64_t new_incarnation() {
  std::random_device rd;
  const uint64_t r = (uint64_t(rd()) << 32) ^ rd();
  const uint64_t t = static_cast<uint64_t>(
      std::chrono::system_clock::now().time_since_epoch().count());
  return (r ^ (t * 0x9E3779B97F4A7C15ull)) | 1;  // never 0
}

void log_line(const std::string& who, const std::string& text) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", &tm);
  std::fprintf(stderr, "%s %s: %s\n", stamp, who.c_str(), text.c_str());
  std::fflush(stderr);
}

double seconds_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

Heartbeat::Heartbeat(transport::Node& node, std::string process, uint32_t id,
                     uint64_t incarnation, double period_s)
    : writer_(node.status_writer()), start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::hours(1)), period_s_(period_s) {
  report_.process = std::move(process);
  report_.id = id;
  report_.incarnation = incarnation;
}

bool Heartbeat::due() const { return seconds_since(last_) >= period_s_; }

void Heartbeat::send(std::vector<std::pair<std::string, double>> values, const std::string& note) {
  report_.uptime_s = seconds_since(start_);
  report_.values = std::move(values);
  report_.note = note.substr(0, protocol::kMaxText);
  writer_.write(report_);
  last_ = std::chrono::steady_clock::now();
}

void add_process_flags(cli::Parser& p, ProcessArgs& a) {
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", a.train_config, "FILE", "networks, replay, observation, curriculum")
      .shows_default("deploy/config/train.yaml");
  p.option("--cluster-config", a.cluster_config, "FILE", "processes and transport")
      .shows_default("deploy/config/cluster.yaml");
  p.option("--id", a.id, "N", "this process's id (actor i seeds from seed + i)").max(1000000);
  p.option("--run-dir", a.run_dir, "DIR", "overrides cluster.yaml's run_dir");
  p.option("--domain", a.domain, "N", "overrides cluster.yaml's transport.domain_id")
      .range(0, 232).shows_default("cluster.yaml's");
  p.flag("--resume", a.resume, "continue from the run directory's checkpoint/snapshot");
}

bool parse_process_args(const char* name, int argc, char** argv, ProcessArgs& a) {
  cli::Parser p(name, "");
  add_process_flags(p, a);
  try {
    a.help = p.parse(argc, argv) == cli::Parsed::kHelp;
    return true;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", name, e.what());
    return false;
  }
}

std::string process_args_help() {
  ProcessArgs unused;
  cli::Parser p("", "");
  add_process_flags(p, unused);
  return p.options_help() + "Stops cleanly on SIGINT/SIGTERM. Logs to stderr.";
}

}  // namespace flatslide
