#include "flatslide/process.h"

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

bool parse_process_args(const char* name, int argc, char** argv, ProcessArgs& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") {
      a.help = true;
      return true;
    }
    if (k == "--resume") {
      a.resume = true;
      continue;
    }
    const bool valued = k == "--config" || k == "--train-config" || k == "--cluster-config" ||
                        k == "--id" || k == "--run-dir" || k == "--domain";
    if (!valued) {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", name, k.c_str());
      return false;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s: %s needs a value (see --help)\n", name, k.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (k == "--config") a.config = v;
    else if (k == "--train-config") a.train_config = v;
    else if (k == "--cluster-config") a.cluster_config = v;
    else if (k == "--run-dir") a.run_dir = v;
    else if (k == "--domain") {
      try {
        a.domain = std::stoi(v);
        if (a.domain < 0 || a.domain > 232) throw std::out_of_range("domain");
      } catch (const std::exception&) {
        std::fprintf(stderr, "%s: --domain needs a number in [0, 232], got '%s'\n", name, v.c_str());
        return false;
      }
    } else {
      try {
        const unsigned long id = std::stoul(v);
        if (id > 1000000) throw std::out_of_range("id");
        a.id = static_cast<uint32_t>(id);
      } catch (const std::exception&) {
        std::fprintf(stderr, "%s: --id needs a number in [0, 1000000], got '%s'\n", name, v.c_str());
        return false;
      }
    }
  }
  return true;
}

std::string process_args_help() {
  return "  --config FILE          the world (default deploy/config/default.yaml)\n"
         "  --train-config FILE    networks, replay, observation, curriculum\n"
         "                         (default deploy/config/train.yaml)\n"
         "  --cluster-config FILE  processes and transport (default deploy/config/cluster.yaml)\n"
         "  --id N                 this process's id (actor i seeds from seed + i)\n"
         "  --run-dir DIR          overrides cluster.yaml's run_dir\n"
         "  --domain N             overrides cluster.yaml's transport.domain_id\n"
         "  --resume               continue from the run directory's checkpoint/snapshot\n"
         "  --help                 this text\n"
         "Stops cleanly on SIGINT/SIGTERM. Logs to stderr.";
}

}  // namespace flatslide
