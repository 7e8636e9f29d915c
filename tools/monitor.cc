// monitor: the distributed run's progress line, from the status and eval
// topics (any host of the DDS domain). See --help.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>

#include "flatslide/cli.h"
#include "flatslide/cluster_config.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"

namespace flatslide {
namespace {

using Clock = std::chrono::steady_clock;

struct Seen {
  protocol::StatusReport report;
  Clock::time_point at;
};

struct Options {
  ProcessArgs process;
  bool line = true;              // \r-refreshed line (else one line per period)
  double timeout = 0;            // s, exit 1 when reached (0: never)
  int64_t until_updates = 0;     // exit 0 once the learner reports this many updates
  int64_t until_weights = 0;     // ... and every actor acts on at least this version
  int actors = 0;                // how many actors --until-weights waits for
  std::string status_log;        // every status report as a JSON line here ("" = none)
};

// `s` for inside a JSON string: quotes, backslashes and controls dropped.
std::string json_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out;
}

double value(const protocol::StatusReport& r, const std::string& key, double fallback = 0) {
  for (const auto& [k, v] : r.values) {
    if (k == key) return v;
  }
  return fallback;
}

class Monitor {
 public:
  Monitor(const ClusterSettings& s, const Options& o)
      : s_(s), o_(o), node_(s.cluster.transport, "monitor"), status_(node_.status_reader()),
        evals_(node_.eval_reader()) {
    if (!o.status_log.empty()) {
      log_ = std::fopen(o.status_log.c_str(), "a");
      if (log_ == nullptr) throw std::runtime_error("monitor: cannot write " + o.status_log);
    }
  }
  ~Monitor() {
    if (log_ != nullptr) std::fclose(log_);
  }
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  int run() {
    const auto start = Clock::now();
    auto last_print = start;
    while (!stop_requested()) {
      poll();
      if (done()) {
        print(start, true);
        return 0;
      }
      if (o_.timeout > 0 && seconds_since(start) > o_.timeout) {
        print(start, true);
        std::fprintf(stderr, "monitor: timeout after %.0f s\n", o_.timeout);
        return 1;
      }
      if (seconds_since(last_print) >= s_.cluster.status_period) {
        print(start, false);
        last_print = Clock::now();
      }
      status_.wait(std::chrono::milliseconds(100));
    }
    print(start, true);
    return 0;
  }

 private:
  void poll() {
    protocol::StatusReport r;
    while (status_.take(r)) {
      const std::string key = r.process + std::to_string(r.id);
      seen_[key] = {r, Clock::now()};
      if (log_ != nullptr) write_status(r);
    }
    protocol::EvalReport e;
    while (evals_.take(e)) evals_by_suite_[e.suite] = e;
  }

  // {"t": unix s, "process", "id", "incarnation", "uptime_s", "values": {...}}
  void write_status(const protocol::StatusReport& r) {
    const double t = std::chrono::duration<double>(
                         std::chrono::system_clock::now().time_since_epoch()).count();
    std::fprintf(log_, "{\"t\": %.3f, \"process\": \"%s\", \"id\": %u, \"incarnation\": \"%llu\", "
                       "\"uptime_s\": %.3f, \"values\": {", t, json_text(r.process).c_str(), r.id,
                 static_cast<unsigned long long>(r.incarnation), r.uptime_s);
    for (size_t i = 0; i < r.values.size(); ++i) {
      const double v = r.values[i].second;
      std::fprintf(log_, "%s\"%s\": ", i ? ", " : "", json_text(r.values[i].first).c_str());
      if (std::isfinite(v)) {
        std::fprintf(log_, "%.17g", v);
      } else {
        std::fprintf(log_, "null");
      }
    }
    std::fprintf(log_, "}}\n");
    std::fflush(log_);
  }

  const protocol::StatusReport* find(const std::string& key) const {
    auto it = seen_.find(key);
    return it == seen_.end() ? nullptr : &it->second.report;
  }

  bool done() const {
    const auto* learner = find("learner0");
    if (o_.until_updates <= 0 && o_.until_weights <= 0) return false;
    if (o_.until_updates > 0 && (!learner || value(*learner, "updates") < o_.until_updates)) {
      return false;
    }
    if (o_.until_weights > 0) {
      int ok = 0;
      for (const auto& [k, v] : seen_) {
        if (v.report.process == "actor" && value(v.report, "weights_version") >= o_.until_weights) ++ok;
      }
      if (ok < std::max(1, o_.actors)) return false;
    }
    return true;
  }

  void print(Clock::time_point start, bool final) {
    std::string line;
    char buf[256];
    const double t = seconds_since(start);
    std::snprintf(buf, sizeof buf, "[%02d:%02d:%02d]", int(t / 3600), int(t / 60) % 60, int(t) % 60);
    line += buf;
    if (const auto* l = find("learner0")) {
      std::snprintf(buf, sizeof buf, " episodes %.0f | updates %.0f (%.1f/s) | w v%.0f | mu %.0f |",
                    value(*l, "episodes"), value(*l, "updates"), value(*l, "updates_per_s"),
                    value(*l, "weights_version"), value(*l, "mu"));
      line += buf;
      line += " success";
      for (int n = 1; n <= 9; ++n) {
        const double r = value(*l, "success_n" + std::to_string(n), -1);
        if (r < 0) continue;
        std::snprintf(buf, sizeof buf, " n%d %.0f%%", n, 100 * r);
        line += buf;
      }
      line += " |";
    } else {
      line += " learner not seen |";
    }
    if (const auto* r = find("replay0")) {
      const double inserts = value(*r, "inserts");
      const double rate = last_inserts_t_ > 0 && t > last_inserts_t_
                              ? (inserts - last_inserts_) / (t - last_inserts_t_) : 0;
      last_inserts_ = inserts;
      last_inserts_t_ = t;
      std::snprintf(buf, sizeof buf, " %.1f transitions/s | replay %.0f + %.0f demo (%.0f%%)%s |",
                    rate, value(*r, "train_size"), value(*r, "demo_size"),
                    100 * value(*r, "train_size") / double(s_.replay.capacity_transitions),
                    value(*r, "accepting", 1) > 0.5 ? "" : " FULL");
      line += buf;
    } else {
      line += " replay not seen |";
    }
    if (!evals_by_suite_.empty()) {
      line += " eval";
      for (const auto& [suite, e] : evals_by_suite_) {
        std::snprintf(buf, sizeof buf, " %s %.0f%% (v%llu)", suite.c_str(), 100 * e.success_rate,
                      (unsigned long long)e.weights_version);
        line += buf;
      }
      line += " |";
    }
    line += " up:";
    for (const auto& [k, v] : seen_) {
      // Silent: no heartbeat for three periods. Busy: beating, and its
      // heartbeat says it is working (the evaluator during a round).
      const bool alive = seconds_since(v.at) < 3 * s_.cluster.status_period + 1;
      const bool busy = value(v.report, "busy") > 0.5;
      line += " " + k + (!alive ? "(silent)" : busy ? "(busy)" : "");
    }
    if (o_.line && !final) {
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
    } else {
      std::fprintf(stderr, "%s%s\n", o_.line ? "\r" : "", line.c_str());
    }
    std::fflush(stderr);
  }

  const ClusterSettings& s_;
  Options o_;
  transport::Node node_;
  transport::Reader<protocol::StatusReport> status_;
  transport::Reader<protocol::EvalReport> evals_;
  std::map<std::string, Seen> seen_;
  std::map<std::string, protocol::EvalReport> evals_by_suite_;
  double last_inserts_ = 0, last_inserts_t_ = 0;
  std::FILE* log_ = nullptr;
};

constexpr const char* kDescription =
    "Prints the distributed run's progress line (episodes, updates/s, weights\n"
    "version, curriculum mu, recent success by object count, transitions/s,\n"
    "replay fill, latest evaluation, which processes are alive) from the status\n"
    "and eval topics. Stops cleanly on SIGINT/SIGTERM.";

void declare(cli::Parser& p, Options& o) {
  p.flag("--log-lines", o.line, "one line per period instead of a refreshed line", false);
  p.option("--timeout", o.timeout, "S", "exit 1 after S seconds, 0: never");
  p.option("--until-updates", o.until_updates, "N",
           "exit 0 once the learner reports N updates, 0: never");
  p.option("--until-weights", o.until_weights, "V",
           "exit 0 once --actors actors act on weights >= V, 0: never");
  p.option("--actors", o.actors, "N", "how many actors --until-weights waits for (at least 1)");
  p.option("--status-log", o.status_log, "FILE", "append every status report to FILE as a JSON line");
  add_process_flags(p, o.process);
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("monitor", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] {
    install_stop_handlers();
    const ClusterSettings s = load_process_settings(o.process);
    Monitor m(s, o);
    return m.run();
  });
}
