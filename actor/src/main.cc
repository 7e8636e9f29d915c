// actor: one single-threaded actor process. Runs episodes (curriculum-drawn
// scenes), publishes transitions and episode results, follows the weights
// and curriculum topics. See --help.
#include <cstdio>
#include <thread>

#include "flatslide/cluster_config.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"

namespace flatslide {
namespace {

using Clock = std::chrono::steady_clock;

struct ActorProcess {
  ClusterSettings s;
  std::string who;
  uint64_t incarnation = new_incarnation();
  transport::Node node;
  ActorCore core;
  transport::Writer<protocol::TransitionBatch> transitions;
  transport::Writer<protocol::EpisodeResult> episodes;
  transport::Reader<protocol::WeightsPacket> weights;
  transport::Reader<protocol::CurriculumBroadcast> curriculum;
  transport::Reader<protocol::StatusReport> status;
  Heartbeat heartbeat;
  Clock::time_point last_learner = Clock::now(), last_replay_status = Clock::now();
  bool replay_accepting = true, paused = false;
  int64_t unsent = 0, published_batches = 0, published_transitions = 0;
  uint64_t bad_weights = 0, bad_curriculum = 0, bad_status = 0;  // rejections logged

  ActorProcess(ClusterSettings settings, uint32_t id)
      : s(std::move(settings)), who("actor" + std::to_string(id)),
        node(s.cluster.transport, who), core(s.app, actor_config(id), model(), make_configured_agent(acting(s)), incarnation),
        transitions(node.transitions_writer()), episodes(node.episodes_writer()),
        weights(node.weights_reader()), curriculum(node.curriculum_reader()),
        status(node.status_reader()),
        heartbeat(node, "actor", id, incarnation, s.cluster.status_period) {}

  // The settings the actor acts by: without actor.lookahead, no look-ahead.
  static ClusterSettings acting(ClusterSettings settings) {
    if (!settings.cluster.actor.lookahead) settings.train.agent.lookahead = 0;
    return settings;
  }
  ActorConfig actor_config(uint32_t id) const {
    ActorConfig c = s.cluster.actor;
    c.id = id;
    return c;
  }
  ActorModel model() const {
    return {s.replay, s.train.trainer.curriculum_config};
  }

  void poll() {
    protocol::WeightsPacket w;
    while (weights.take(w)) {
      std::string error;
      if (core.set_weights(w, &error)) {
        last_learner = Clock::now();
      } else {
        log_line(who, "refused weights v" + std::to_string(w.version) + ": " + error);
      }
    }
    protocol::CurriculumBroadcast c;
    while (curriculum.take(c)) {
      std::string error;
      if (!core.set_curriculum(c, &error)) log_line(who, "refused curriculum: " + error);
    }
    protocol::StatusReport st;
    while (status.take(st)) {
      if (st.process == "learner") last_learner = Clock::now();
      if (st.process != "replay") continue;
      last_replay_status = Clock::now();
      for (const auto& [k, v] : st.values) {
        if (k == "accepting") replay_accepting = v > 0.5;
      }
    }
    log_rejections(who, weights, bad_weights);
    log_rejections(who, curriculum, bad_curriculum);
    log_rejections(who, status, bad_status);
  }

  // Publishes what the core has ready; a refused write is retried next
  // round (nothing is dropped here).
  void publish() {
    protocol::TransitionBatch b;
    while (core.take_batch(b)) {
      if (transitions.write(b)) {
        ++published_batches;
        published_transitions += int64_t(b.transitions.size());
      } else {
        ++unsent;
        log_line(who, "could not publish batch " + std::to_string(b.sequence) + ": " +
                          transitions.last_error());
      }
    }
    protocol::EpisodeResult r;
    while (core.take_episode(r)) episodes.write(r);
  }

  std::string note() const {
    const double silent = seconds_since(last_learner);
    if (transitions.matched() == 0) return "waiting for the replay service";
    if (paused) return "paused: the replay asks actors to wait (rate limiter)";
    if (silent > s.cluster.learner_silence) {
      return "learner silent " + std::to_string(int(silent)) + " s; acting on weights v" +
             std::to_string(core.weights_version());
    }
    return core.weights_version() == 0 ? "random policy until the first weights" : "";
  }

  void beat() {
    if (!heartbeat.due()) return;
    const std::string n = note();
    heartbeat.send({{"env_steps", double(core.env_steps())},
                    {"episodes", double(core.episodes())},
                    {"weights_version", double(core.weights_version())},
                    {"curriculum_version", double(core.curriculum_version())},
                    {"demo_starts", double(core.demo_starts())},
                    {"expert_steps", double(core.expert_steps())},
                    {"unsent_batches", double(unsent)}},
                   n);
    static std::string last_note;
    if (n != last_note) log_line(who, n.empty() ? "running" : n);
    last_note = n;
  }

  int run() {
    log_line(who, "incarnation " + std::to_string(incarnation) + ", domain " +
                      std::to_string(s.cluster.transport.domain_id));
    while (!stop_requested()) {
      poll();
      // Fresh replay status only: a replay that died stops asking us to wait.
      paused = !replay_accepting && seconds_since(last_replay_status) < 5.0;
      if (transitions.matched() == 0 || paused) {
        beat();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      core.step();
      publish();
      beat();
    }
    if (!transitions.wait_acknowledged(std::chrono::seconds(2))) {
      log_line(who, "the replay did not acknowledge every batch before the stop");
    }
    log_line(who, "stopping after " + std::to_string(core.episodes()) + " episodes; published " +
                      std::to_string(published_transitions) + " transitions in " +
                      std::to_string(published_batches) + " batches");
    return 0;
  }
};

constexpr const char* kDescription =
      "One actor of the distributed system: runs MuJoCo episodes whose object count\n"
      "follows the learner's curriculum, publishes transitions and episode results,\n"
      "follows the weights topic (random policy until the first weights arrive).\n"
      "Waits while no replay service is matched or the replay asks actors to pause.";

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  return process_main("actor", argc, argv, kDescription,
                      [](const ProcessArgs& a, ClusterSettings&& s) {
                        ActorProcess p(std::move(s), a.id);
                        return p.run();
                      });
}
