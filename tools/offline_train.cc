// offline_train: the imitation ceiling. An agent trained on the demonstration
// buffer B_d alone (replay.demo_file; no env step of its own), scored
// greedily on suites as it learns. See --help.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "flatslide/cli.h"
#include "flatslide/cluster_config.h"
#include "flatslide/metrics_writer.h"
#include "flatslide/scene_file.h"

namespace flatslide {
namespace {

constexpr int64_t kLogEvery = 200;  // updates between "update" metric lines (as the learner's)

struct Args {
  std::string config, train_config, cluster_config;
  std::string out = "runs/offline";
  int64_t updates = 20000;
  int batch = LearnerConfig{}.batch_size;
  int64_t eval_every = 2000;
  std::vector<std::string> suites = {"r3", "r9", "c9"};
  int episodes = 20;  // per suite and evaluation
};

constexpr const char* kDescription =
    "Trains the configured agent (train.yaml) on the demonstration buffer alone:\n"
    "replay.demo_file of cluster.yaml, which must match the settings (as the\n"
    "replay checks; tools/record_demos makes it). Batches drawn uniformly from\n"
    "B_d, seeded by the world's seed. Every --eval-every updates, greedy episodes\n"
    "on the first --episodes scenes of each suite. Writes OUT/metrics.jsonl\n"
    "(tools/plot_metrics draws it), OUT/train.yaml and OUT/checkpoint/agent\n"
    "(tools/evaluate --checkpoint OUT/checkpoint scores it).";

void declare(cli::Parser& p, Args& a) {
  p.option("--out", a.out, "DIR", "output folder");
  p.option("--updates", a.updates, "N", "learner updates").min(1);
  p.option("--batch", a.batch, "B", "transitions per update").min(1);
  p.option("--eval-every", a.eval_every, "N", "updates between evaluations").min(1);
  p.option("--suites", a.suites, "r3,r9,...", "evaluation suites");
  p.option("--episodes", a.episodes, "N", "scenes per suite and evaluation").min(1);
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", a.train_config, "FILE", "the agent")
      .shows_default("deploy/config/train.yaml");
  p.option("--cluster-config", a.cluster_config, "FILE", "replay.demo_file")
      .shows_default("deploy/config/cluster.yaml");
}

std::vector<Transition> load_demonstrations(const ClusterSettings& s) {
  DemonstrationFileInfo found;
  std::vector<Transition> demos =
      read_demonstration_file(s.cluster.replay.demo_file, demonstration_file_info(s), &found);
  std::fprintf(stderr, "offline_train: %zu transitions of %d demonstrations from %s\n",
               demos.size(), found.episodes, s.cluster.replay.demo_file.c_str());
  if (demos.empty()) throw std::runtime_error(s.cluster.replay.demo_file + " holds no transition");
  return demos;
}

void evaluate(SlideEnv& env, Agent& agent, const std::vector<Suite>& suites, uint64_t seed,
              int64_t updates, MetricsWriter& metrics) {
  std::printf("update %lld:", (long long)updates);
  for (const Suite& suite : suites) {
    const EpisodeTally t = run_agent_episodes(env, agent, suite.scenes, seed);
    metrics.eval(0, updates, suite.name, t.episodes, t.success_rate(), t.mean_actions(), t.falls);
    std::printf(" %s %.0f%% / %.2f", suite.name.c_str(), 100 * t.success_rate(), t.mean_actions());
  }
  std::printf("\n");
  std::fflush(stdout);
}

int run(const Args& a) {
  const ClusterSettings s = load_cluster_settings(a.config, a.train_config, a.cluster_config);
  const std::vector<Transition> demos = load_demonstrations(s);
  std::vector<Suite> suites;
  for (const std::string& name : a.suites) {
    Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + name + ".yaml");
    if (suite.scenes.size() > size_t(a.episodes)) suite.scenes.resize(size_t(a.episodes));
    suite.name = name;
    suites.push_back(std::move(suite));
  }
  const std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);
  std::ofstream(out / "train.yaml") << dump_train_settings(s.train);
  MetricsWriter metrics((out / "metrics.jsonl").string(), /*append=*/false);
  const std::unique_ptr<Agent> agent = make_configured_agent(s);
  SlideEnv env({s.app.sim, s.app.task, s.app.reward});
  std::mt19937_64 rng(s.app.seed + 7);
  std::uniform_int_distribution<size_t> pick(0, demos.size() - 1);
  std::vector<Transition> batch(size_t(a.batch));
  const auto t0 = std::chrono::steady_clock::now();
  int64_t skipped = 0;
  for (int64_t u = 1; u <= a.updates; ++u) {
    for (Transition& t : batch) t = demos[pick(rng)];
    const UpdateStats stats = agent->update(batch, batch.size(), rng);
    skipped += stats.skipped_steps;
    const bool eval_due = u % a.eval_every == 0 || u == a.updates;
    if (u % kLogEvery == 0 || eval_due) {
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      metrics.update(0, u, stats, double(u) / secs, demos.size(), skipped);
    }
    if (eval_due) evaluate(env, *agent, suites, s.app.seed, u, metrics);
  }
  agent->save(out / "checkpoint" / "agent");
  std::printf("{\"updates\": %lld, \"demo_transitions\": %zu}\n", (long long)a.updates,
              demos.size());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  flatslide::Args a;
  flatslide::cli::Parser p("offline_train", flatslide::kDescription);
  flatslide::declare(p, a);
  return flatslide::cli::run_main(p, argc, argv, [&] { return flatslide::run(a); });
}
