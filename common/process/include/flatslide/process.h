// What every process of the distributed system shares: stop signals, an
// incarnation number, the heartbeat on the status topic, timestamped log
// lines and the common command line.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/transport.h"

namespace flatslide {

// SIGINT and SIGTERM set a flag (the loops poll it and stop cleanly).
void install_stop_handlers();
bool stop_requested();
void request_stop();

// A number drawn at process start (random device and clock), so a restarted
// process's sequence numbers are never mistaken for duplicates.
uint64_t new_incarnation();

// "YYYY-MM-DD HH:MM:SS NAME: text" (UTC) to stderr (the process's log file).
void log_line(const std::string& who, const std::string& text);

// Logs a reader's newly rejected messages: how many, and the last reason
// (which names the topic and the sending writer). `reported` keeps the
// count already logged.
template <class Reader>
void log_rejections(const std::string& who, const Reader& reader, uint64_t& reported) {
  if (reader.rejected() == reported) return;
  log_line(who, std::to_string(reader.rejected() - reported) +
                    " invalid message(s) dropped; last: " + reader.last_rejection());
  reported = reader.rejected();
}

// Seconds since `since` on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point since);

class Heartbeat {
 public:
  Heartbeat(transport::Node& node, std::string process, uint32_t id, uint64_t incarnation,
            double period_s);
  bool due() const;
  // Publishes now (values named for the monitor's progress line).
  void send(std::vector<std::pair<std::string, double>> values, const std::string& note);

 private:
  transport::Writer<protocol::StatusReport> writer_;
  protocol::StatusReport report_;
  std::chrono::steady_clock::time_point start_, last_;
  double period_s_;
};

// The command line of the process mains:
//   --config FILE --train-config FILE --cluster-config FILE --id N
//   --run-dir DIR --domain N --resume --help
// --run-dir and --domain override cluster.yaml's run_dir and
// transport.domain_id (apply_overrides).
struct ProcessArgs {
  std::string config, train_config, cluster_config;
  std::string run_dir;   // "" = the config's
  int domain = -1;       // -1 = the config's
  uint32_t id = 0;
  bool resume = false;
  bool help = false;
};
// False (after printing why) on a bad command line.
bool parse_process_args(const char* name, int argc, char** argv, ProcessArgs& out);
// Declares those flags on a program's own parser (one that has more).
namespace cli { class Parser; }
void add_process_flags(cli::Parser& parser, ProcessArgs& out);
// The shared part of every --help.
std::string process_args_help();

}  // namespace flatslide
