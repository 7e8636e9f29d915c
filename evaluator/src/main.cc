// evaluator: scores the live policy (the weights topic) on fixed scene
// suites every E weight versions. See --help.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "flatslide/cluster_config.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"

namespace flatslide {
namespace {

struct EvaluatorProcess {
  ClusterSettings s;
  std::string who = "evaluator";
  uint64_t incarnation = new_incarnation();
  transport::Node node;
  EvaluatorCore core;
  transport::Reader<protocol::WeightsPacket> weights;
  transport::Writer<protocol::EvalReport> evals;
  Heartbeat heartbeat;
  uint64_t latest_version = 0, bad_weights = 0;
  protocol::EvalReport last;

  explicit EvaluatorProcess(ClusterSettings settings)
      : s(std::move(settings)), node(s.cluster.transport, who),
        core(s.app, s.cluster.evaluator, make_configured_agent(acting(s)), s.cluster.run_dir),
        weights(node.weights_reader()), evals(node.eval_writer()),
        heartbeat(node, "evaluator", 0, incarnation, s.cluster.status_period) {}

  // The settings it acts by: without evaluator.rollout, the one-slide
  // look-ahead by value over at most 3 candidates (the act it has always
  // had; 3 did best by value without a rollout), whatever train.yaml acts by.
  static ClusterSettings acting(ClusterSettings settings) {
    if (!settings.cluster.evaluator.rollout) {
      PerObjectTd3Config& a = settings.train.agent;
      a.lookahead_rollout = 0;
      a.lookahead_actions = false;
      a.lookahead_expert = false;
      a.lookahead_refine_d.clear();
      a.lookahead_refine_theta.clear();
      a.lookahead = std::min(a.lookahead, 3);
    }
    return settings;
  }

  void poll() {
    protocol::WeightsPacket w;
    while (weights.take(w)) {
      if (latest_version == 0) log_line(who, "first weights: v" + std::to_string(w.version));
      latest_version = w.version;
      std::string error;
      if (!core.offer(w, &error)) log_line(who, "refused weights v" + std::to_string(w.version) +
                                                    ": " + error);
    }
    log_rejections(who, weights, bad_weights);
  }

  void beat() {
    if (!heartbeat.due()) return;
    heartbeat.send({{"latest_version", double(latest_version)},
                    {"evaluated_version", double(core.last_evaluated_version())},
                    {"busy", core.busy() ? 1.0 : 0.0}},
                   core.busy() ? "evaluating" : "");
  }

  int run() {
    log_line(who, "waiting for weights (every " +
                      std::to_string(s.cluster.evaluator.every_versions) + " versions)");
    while (!stop_requested()) {
      poll();
      if (auto r = core.run_next()) {
        evals.write(*r);
        char line[200];
        std::snprintf(line, sizeof line, "v%llu %s: success %.0f%%, %.2f actions, %d falls",
                      (unsigned long long)r->weights_version, r->suite.c_str(),
                      100 * r->success_rate, r->mean_actions, r->falls);
        log_line(who, line);
      } else if (!core.busy()) {
        weights.wait(std::chrono::milliseconds(200));
      }
      beat();
    }
    return 0;
  }
};

constexpr const char* kDescription =
      "Scores the live policy greedily on the configured suites (evaluator.suites,\n"
      "evaluator.episodes_per_suite scenes each) every evaluator.every_versions\n"
      "weight versions; writes RUN_DIR/evals.jsonl and publishes each result.";

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  return process_main("evaluator", argc, argv, kDescription,
                      [](const ProcessArgs&, ClusterSettings&& s) {
                        EvaluatorProcess p(std::move(s));
                        return p.run();
                      });
}
