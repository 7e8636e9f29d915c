// replay: the replay service process. Holds the train and demo buffers,
// answers the learner's sample requests, writes snapshots when the learner
// checkpoints and on stop. See --help.
#include <cstdio>
#include <filesystem>
#include <atomic>
#include <map>
#include <mutex>
#include <utility>
#include <memory>
#include <thread>

#include "flatslide/atomic_dir.h"
#include "flatslide/cluster_config.h"
#include "flatslide/demonstration_thread.h"
#include "flatslide/demonstrations.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"

namespace flatslide {
namespace {

struct ReplayProcess {
  ClusterSettings s;
  std::string who = "replay";
  uint64_t incarnation = new_incarnation();
  std::filesystem::path snapshot_dir;
  transport::Node node;
  ReplayService service;
  transport::Reader<protocol::TransitionBatch> transitions;
  transport::Reader<protocol::SampleRequest> requests;
  transport::Reader<protocol::Command> commands;
  std::map<uint32_t, transport::Writer<protocol::SampleReply>> replies;  // per learner
  Heartbeat heartbeat;
  std::unique_ptr<DemonstrationThread> demos;  // while demonstrations are being recorded
  std::vector<Transition> recorded;            // ... and what it recorded, for replay.demo_file
  uint64_t requests_served = 0, last_command = 0;
  uint64_t bad_transitions = 0, bad_requests = 0, bad_commands = 0;  // rejections logged
  bool failed = false;  // stopping for an error: the exit status says so
  bool announced_accepting = true;  // what the last status told the actors

  explicit ReplayProcess(ClusterSettings settings)
      : s(std::move(settings)), snapshot_dir(std::filesystem::path(s.cluster.run_dir) / "replay"),
        node(s.cluster.transport, who), service(s.replay, s.cluster.replay.service),
        transitions(node.transitions_reader()), requests(node.sample_request_reader()),
        commands(node.command_reader()),
        heartbeat(node, "replay", 0, incarnation, s.cluster.status_period) {}

  void start(bool resume) {
    if (resume && std::filesystem::exists(readable_directory(snapshot_dir) / "service.txt")) {
      load_with_fallback(
          snapshot_dir, [&](const std::filesystem::path& p) { service.load(p); },
          [&](const std::string& why) { log_line(who, why); });
      const auto f = service.figures();
      log_line(who, "resumed the snapshot in " + snapshot_dir.string() + ": " +
                        std::to_string(f.train_size) + " train, " + std::to_string(f.demo_size) +
                        " demo transitions, " + std::to_string(f.inserts) + " inserts, " +
                        std::to_string(f.samples) + " samples so far");
      return;
    }
    if (resume) log_line(who, "no snapshot in " + snapshot_dir.string() + ": starting fresh");
    const int n = s.cluster.replay.demo_episodes;
    if (n <= 0) return;
    if (load_demonstration_file()) return;
    log_line(who, "recording " + std::to_string(n) +
                      " expert demonstrations on a second thread while serving");
    demos = std::make_unique<DemonstrationThread>(
        recorder_source(std::make_unique<DemonstrationRecorder>(
            s.app, s.train.trainer.curriculum_config, n, s.replay.n_step, s.replay.gamma,
            demo_info().seed)));
  }

  DemonstrationFileInfo demo_info() const { return demonstration_file_info(s); }

  // B_d from replay.demo_file when it matches this run; false (and why in
  // the log) when there is none to use.
  bool load_demonstration_file() {
    const std::string& file = s.cluster.replay.demo_file;
    if (file.empty()) return false;
    if (const std::string why = demonstration_file_mismatch(file, demo_info()); !why.empty()) {
      log_line(who, "not using the demonstration file: " + why);
      return false;
    }
    try {
      DemonstrationFileInfo found;
      service.add_demonstrations(read_demonstration_file(file, demo_info(), &found));
      log_line(who, std::to_string(found.episodes) + " demonstrations (" +
                        std::to_string(found.successes) + " successful), " +
                        std::to_string(found.transitions) + " transitions in B_d, from " + file);
      return true;
    } catch (const std::exception& e) {
      log_line(who, std::string("not using the demonstration file: ") + e.what());
      return false;
    }
  }

  // Moves finished demonstration episodes into B_d.
  void collect_demonstrations() {
    if (!demos) return;
    const bool done = demos->done();  // before take(): nothing arrives after a done
    add_recorded(demos->take());
    if (!done) return;
    const DemonstrationSummary sum = demos->summary();
    if (const std::string error = demos->error(); !error.empty()) {
      log_line(who, "the demonstration recorder failed after " + std::to_string(sum.episodes) +
                        " episodes: " + error + "; stopping (B_d is incomplete)");
      demos.reset();
      failed = true;
      request_stop();
      return;
    }
    log_line(who, std::to_string(sum.episodes) + " demonstrations (" +
                      std::to_string(sum.successes) + " successful), " +
                      std::to_string(sum.transitions) + " transitions in B_d");
    demos.reset();
    save_demonstration_file(sum);
    recorded.clear();
    recorded.shrink_to_fit();
  }

  void add_recorded(std::vector<Transition> batch) {
    if (!s.cluster.replay.demo_file.empty()) {
      recorded.insert(recorded.end(), batch.begin(), batch.end());
    }
    service.add_demonstrations(std::move(batch));
  }

  // Writes the recorded demonstrations to replay.demo_file for the next
  // fresh start (only a complete recording: a stop during it writes none).
  void save_demonstration_file(const DemonstrationSummary& sum) {
    const std::string& file = s.cluster.replay.demo_file;
    if (file.empty() || sum.episodes != s.cluster.replay.demo_episodes) return;
    try {
      DemonstrationFileInfo info = demo_info();
      info.successes = sum.successes;
      write_demonstration_file(file, recorded, info);
      log_line(who, "demonstrations written to " + file);
    } catch (const std::exception& e) {
      log_line(who, std::string("could not write the demonstration file: ") + e.what());
    }
  }

  transport::Writer<protocol::SampleReply>& reply_writer(uint32_t learner) {
    auto it = replies.find(learner);
    if (it == replies.end()) it = replies.emplace(learner, node.sample_reply_writer(learner)).first;
    return it->second;
  }

  void snapshot(const std::string& why) {
    service.save(snapshot_dir);
    log_line(who, "snapshot written to " + snapshot_dir.string() + " (" + why + ")");
  }

  // One round of work; false when there was nothing to do.
  bool round() {
    bool busy = false;
    protocol::TransitionBatch b;
    while (transitions.take(b)) {
      if (const std::string note = service.receive(b); !note.empty()) log_line(who, note);
      busy = true;
    }
    service.drain();
    protocol::SampleRequest q;
    while (requests.take(q)) {
      reply_writer(q.learner_id).write(service.sample(q));
      ++requests_served;
      busy = true;
    }
    protocol::Command c;
    while (commands.take(c)) {
      if (c.kind == protocol::Command::Kind::kStop) request_stop();
      if (c.kind == protocol::Command::Kind::kCheckpoint && c.id != last_command) {
        last_command = c.id;
        snapshot("learner checkpoint " + std::to_string(c.id));
      }
    }
    log_rejections(who, transitions, bad_transitions);
    log_rejections(who, requests, bad_requests);
    log_rejections(who, commands, bad_commands);
    return busy;
  }

  // A change of accepting() is sent at once, not a period later: paused
  // actors resume as soon as the queue has room. Waiting for the period let
  // every actor run for up to a period, overfill the queue and then wait
  // 5-8 s for it to drain (8 actors on 2 cores).
  void beat() {
    const bool accepting = service.accepting();
    if (!heartbeat.due() && accepting == announced_accepting) return;
    announced_accepting = accepting;
    const auto f = service.figures();
    heartbeat.send({{"accepting", accepting ? 1.0 : 0.0},
                    {"train_size", double(f.train_size)},
                    {"demo_size", double(f.demo_size)},
                    {"train_bytes", double(f.train_bytes)},
                    {"inserts", double(f.inserts)},
                    {"samples", double(f.samples)},
                    {"pending", double(f.pending)},
                    {"lost_batches", double(f.lost_batches)},
                    {"duplicate_batches", double(f.duplicate_batches)},
                    {"rejected_transitions", double(f.rejected_transitions)},
                    {"rejected_messages", double(transitions.rejected() + requests.rejected())},
                    {"requests", double(requests_served)}},
                   !accepting ? "pending queue full: actors asked to wait"
                   : demos ? "recording demonstrations" : "");
  }

  int run(bool resume) {
    start(resume);
    log_line(who, "serving (incarnation " + std::to_string(incarnation) + ")");
    while (!stop_requested()) {
      if (!round()) transitions.wait(std::chrono::milliseconds(2));
      collect_demonstrations();
      beat();
    }
    snapshot("stop");
    const auto f = service.figures();
    for (const auto& t : service.tallies()) {
      log_line(who, "received from actor " + std::to_string(t.actor_id) + ": " +
                        std::to_string(t.transitions) + " transitions in " +
                        std::to_string(t.batches) + " batches");
    }
    log_line(who, "lost batches " + std::to_string(f.lost_batches) + ", duplicates " +
                      std::to_string(f.duplicate_batches) + ", rejected transitions " +
                      std::to_string(f.rejected_transitions));
    return failed ? 1 : 0;
  }
};

constexpr const char* kDescription =
      "The replay service: train buffer B_t and demo buffer B_d (expert\n"
      "demonstrations at a fresh start: replay.demo_file when it matches, else\n"
      "recorded here and written to it), the samples-per-insert rate\n"
      "limiter, sample replies to the learner. Snapshots to RUN_DIR/replay when the\n"
      "learner checkpoints and on stop; --resume loads it.";

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  return process_main("replay", argc, argv, kDescription,
                      [](const ProcessArgs& a, ClusterSettings&& s) {
                        ReplayProcess p(std::move(s));
                        return p.run(a.resume);
                      });
}
