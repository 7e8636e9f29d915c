// record_demos: makes the distributed run's demonstration buffer B_d
// beforehand (replay.demo_file), on several threads. See --help.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "flatslide/cluster_config.h"
#include "flatslide/demonstrations.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string config, train_config, cluster_config;
  std::string out;      // "" = the cluster config's replay.demo_file
  int threads = 2;
  bool if_missing = false;
};

constexpr const char* kDescription =
    "Records the scripted expert's demonstrations that the replay service puts\n"
    "into B_d at a fresh start (cluster replay.demo_episodes of them, the same\n"
    "scenes, seeds and order as the replay's own recording) on N threads, and\n"
    "writes them to --out and FILE.txt. --if-missing: do nothing when FILE already\n"
    "matches the settings (deploy/run_local.sh --demos-first calls it so before a\n"
    "fresh run). The result does not depend on N. Progress on stderr; exit 0 when\n"
    "the file is written or already matches.";

void declare(cli::Parser& p, Args& a) {
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", a.train_config, "FILE", "networks, replay, observation, curriculum")
      .shows_default("deploy/config/train.yaml");
  p.option("--cluster-config", a.cluster_config, "FILE", "processes and transport")
      .shows_default("deploy/config/cluster.yaml");
  p.option("--out", a.out, "FILE", "the demonstration file")
      .shows_default("the cluster config's replay.demo_file");
  p.option("--threads", a.threads, "N", "recording threads").range(1, 64);
  p.flag("--if-missing", a.if_missing, "do nothing when FILE already matches the settings");
}

int run(const Args& a) {
  const ClusterSettings s = load_cluster_settings(a.config, a.train_config, a.cluster_config);
  const std::string file = a.out.empty() ? s.cluster.replay.demo_file : a.out;
  if (file.empty()) {
    std::fprintf(stderr, "record_demos: no --out and replay.demo_file is \"\": nothing to do\n");
    return a.if_missing ? 0 : 2;
  }
  DemonstrationFileInfo info = demonstration_file_info(s);
  if (info.episodes == 0) {
    std::fprintf(stderr, "record_demos: replay.demo_episodes is 0: nothing to record\n");
    return 0;
  }
  const std::string why = demonstration_file_mismatch(file, info);
  if (a.if_missing && why.empty()) {
    std::fprintf(stderr, "record_demos: %s matches the settings; not recorded again\n",
                 file.c_str());
    return 0;
  }
  if (!why.empty()) std::fprintf(stderr, "record_demos: recording (%s)\n", why.c_str());
  std::atomic<int> finished{0};
  DemonstrationSummary summary;
  std::vector<Transition> transitions;
  const auto start = std::chrono::steady_clock::now();
  std::atomic<bool> done{false};
  std::string error;
  std::thread worker([&] {
    try {
      transitions = expert_demonstrations(s.app, s.train.trainer.curriculum_config,
                                          info.episodes, info.n_step, info.gamma, info.seed,
                                          &summary, a.threads, &finished);
    } catch (const std::exception& e) {
      error = e.what();
    }
    done = true;
  });
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (!done.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    std::fprintf(stderr, "\rrecord_demos: %d / %d episodes, %.0f s", finished.load(),
                 info.episodes, elapsed());
  }
  worker.join();
  std::fprintf(stderr, "\n");
  if (!error.empty()) throw std::runtime_error(error);
  info.successes = summary.successes;
  write_demonstration_file(file, transitions, info);
  std::printf("record_demos: %d demonstrations (%d successful), %zu transitions in %.1f s on %d "
              "threads -> %s\n",
              summary.episodes, summary.successes, transitions.size(), elapsed(), a.threads,
              file.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("record_demos", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
