// learner: the learner process. Requests batches from the replay service,
// updates the networks, publishes weights and the curriculum, checkpoints.
// See --help.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "flatslide/atomic_dir.h"
#include "flatslide/cluster_config.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"

namespace flatslide {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRequestTimeout = 2.0;   // s before a request is sent again
constexpr double kRetryBackoff = 0.02;    // s after a "retry"/"not ready" reply

struct LearnerProcess {
  ClusterSettings s;
  uint32_t id;
  std::string who;
  uint64_t incarnation = new_incarnation();
  std::filesystem::path run_dir, checkpoint_dir;
  transport::Node node;
  LearnerCore core;
  transport::Writer<protocol::SampleRequest> requests;
  transport::Reader<protocol::SampleReply> replies;
  transport::Writer<protocol::WeightsPacket> weights;
  transport::Writer<protocol::CurriculumBroadcast> curriculum;
  transport::Writer<protocol::Command> commands;
  transport::Reader<protocol::EpisodeResult> episodes;
  transport::Reader<protocol::EvalReport> evals;
  Heartbeat heartbeat;
  uint64_t request_id = 0;
  bool outstanding = false;
  Clock::time_point sent = Clock::now(), not_before = Clock::now();
  Clock::time_point start = Clock::now();
  int64_t updates_at_start = 0, timeouts = 0, retries = 0, skipped_reported = 0;
  protocol::ReplayFigures replay;
  uint64_t bad_replies = 0, bad_episodes = 0, bad_evals = 0;  // rejections logged
  std::string note;

  LearnerProcess(ClusterSettings settings, uint32_t learner_id)
      : s(std::move(settings)), id(learner_id), who("learner" + std::to_string(id)), run_dir(s.cluster.run_dir),
        checkpoint_dir(run_dir / "checkpoint"), node(s.cluster.transport, who),
        core(s.app, learner_config(id), model(), make_configured_agent(s), run_dir), requests(node.sample_request_writer()),
        replies(node.sample_reply_reader(id)), weights(node.weights_writer()),
        curriculum(node.curriculum_writer()), commands(node.command_writer()),
        episodes(node.episodes_reader()), evals(node.eval_reader()),
        heartbeat(node, "learner", id, incarnation, s.cluster.status_period) {}

  LearnerConfig learner_config(uint32_t learner_id) const {
    LearnerConfig c = s.cluster.learner;
    c.id = learner_id;
    return c;
  }
  LearnerModel model() const {
    return {s.train.trainer.curriculum_config};
  }

  // RUN/train.yaml, RUN/config.yaml and RUN/cluster.yaml: the settings the
  // weights are trained with, beside the checkpoint (as tools/train writes
  // the first two), so that evaluate, run_episode and q_probe read the run's
  // observation and agent settings even after the defaults change, and the
  // run's rate limiter, curriculum switches and command-line overrides stay
  // on record. Rewritten at every start.
  void write_settings() const {
    std::filesystem::create_directories(run_dir);
    const std::pair<const char*, std::string> files[] = {
        {"train.yaml", dump_train_settings(s.train)}, {"config.yaml", dump_app_config(s.app)},
        {"cluster.yaml", dump_cluster_config(s.cluster)}};
    for (const auto& [name, text] : files) {
      std::ofstream out(run_dir / name);
      out << text;
      if (!out) log_line(who, "could not write " + (run_dir / name).string());
    }
  }

  void checkpoint(const std::string& why) {
    core.save(checkpoint_dir);
    protocol::Command c;
    c.kind = protocol::Command::Kind::kCheckpoint;
    c.id = static_cast<uint64_t>(core.counters().updates) + 1;
    c.directory = (run_dir / "replay").string();
    commands.write(c);
    log_line(who, "checkpoint at update " + std::to_string(core.counters().updates) + " (" +
                      why + "), replay asked to snapshot");
  }

  void request() {
    const auto now = Clock::now();
    if (outstanding && seconds_since(sent) < kRequestTimeout) return;
    if (outstanding) {
      ++timeouts;
      note = "replay silent: request " + std::to_string(request_id) + " timed out";
    }
    if (now < not_before) return;
    protocol::SampleRequest q;
    q.learner_id = id;
    q.request_id = ++request_id;
    q.batch_size = static_cast<uint32_t>(s.cluster.learner.batch_size);
    outstanding = requests.write(q);
    sent = now;
  }

  void take_replies() {
    protocol::SampleReply r;
    if (!replies.wait(std::chrono::milliseconds(outstanding ? 20 : 1))) return;
    while (replies.take(r)) {
      if (r.request_id != request_id) continue;  // a late answer to a resent request
      outstanding = false;
      replay = r.figures;
      note.clear();
      if (r.status == protocol::SampleStatus::kOk) {
        core.train(r.transitions, r.demo_count);
      } else {
        ++retries;
        not_before = Clock::now() + std::chrono::milliseconds(int(kRetryBackoff * 1000));
      }
    }
  }

  void take_reports() {
    protocol::EpisodeResult e;
    while (episodes.take(e)) core.on_episode(e);
    protocol::EvalReport v;
    while (evals.take(v)) core.on_eval(v);
    log_rejections(who, replies, bad_replies);
    log_rejections(who, episodes, bad_episodes);
    log_rejections(who, evals, bad_evals);
  }

  void publish() {
    if (core.weights_due()) weights.write(core.next_weights());
    if (core.curriculum_due()) curriculum.write(core.next_curriculum());
    if (core.checkpoint_due()) checkpoint("every " +
                                          std::to_string(s.cluster.learner.checkpoint_every_updates) +
                                          " updates");
  }

  void beat() {
    if (!heartbeat.due()) return;
    const LearnerCounters& c = core.counters();
    const double rate = double(c.updates - updates_at_start) / std::max(1e-9, seconds_since(start));
    std::vector<std::pair<std::string, double>> v = {
        {"updates", double(c.updates)},       {"updates_per_s", rate},
        {"episodes", double(c.episodes)},     {"env_steps", double(c.env_steps)},
        {"weights_version", double(c.weights_version)},
        {"mu", double(core.curriculum_mu())}, {"critic_loss", core.last_update().critic_loss},
        {"q_mean", core.last_update().q_mean}, {"request_timeouts", double(timeouts)},
        {"rejected_messages", double(replies.rejected() + episodes.rejected())},
        {"skipped_steps", double(c.skipped_steps)}};
    if (c.skipped_steps > skipped_reported) {
      log_line(who, std::to_string(c.skipped_steps - skipped_reported) +
                        " optimiser steps skipped since the last report: non-finite gradient");
      skipped_reported = c.skipped_steps;
    }
    for (int n = 1; n <= 9; ++n) {
      const double r = core.recent_success(n);
      if (r >= 0) v.push_back({"success_n" + std::to_string(n), r});
    }
    heartbeat.send(std::move(v), note);
  }

  int run(bool resume) {
    if (resume && std::filesystem::exists(readable_directory(checkpoint_dir) / "learner.txt")) {
      load_with_fallback(
          checkpoint_dir, [&](const std::filesystem::path& p) { core.load(p); },
          [&](const std::string& why) { log_line(who, why); });
      log_line(who, "resumed " + checkpoint_dir.string() + " at update " +
                        std::to_string(core.counters().updates) + ", weights v" +
                        std::to_string(core.counters().weights_version));
      weights.write(core.next_weights());
    } else if (resume) {
      log_line(who, "no checkpoint in " + checkpoint_dir.string() + ": starting fresh");
    }
    write_settings();
    updates_at_start = core.counters().updates;
    log_line(who, "learning (incarnation " + std::to_string(incarnation) + ")");
    while (!stop_requested() && !core.done()) {
      request();
      take_replies();
      take_reports();
      publish();
      beat();
    }
    checkpoint(core.done() ? "max_updates reached" : "stop");
    return 0;
  }
};

constexpr const char* kDescription =
      "The learner: requests minibatches from the replay service, updates the\n"
      "paper's networks (TD3, weight sharing), publishes weights every K updates\n"
      "and the curriculum state, writes RUN_DIR/metrics.jsonl and checkpoints to\n"
      "RUN_DIR/checkpoint (asking the replay to snapshot with it); --resume\n"
      "continues from it.";

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  return process_main("learner", argc, argv, kDescription,
                      [](const ProcessArgs& a, ClusterSettings&& s) {
                        LearnerProcess p(std::move(s), a.id);
                        return p.run(a.resume);
                      });
}
