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

#include "cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string config, train_config, cluster_config;
  std::string out;      // "" = the cluster config's replay.demo_file
  int threads = 2;
  bool if_missing = false;
};

void print_help() {
  std::puts(
      "usage: record_demos [--config FILE] [--train-config FILE] [--cluster-config FILE]\n"
      "                    [--out FILE] [--threads N] [--if-missing] [--help]\n"
      "\n"
      "Records the scripted expert's demonstrations that the replay service puts\n"
      "into B_d at a fresh start (cluster replay.demo_episodes of them, the same\n"
      "scenes, seeds and order as the replay's own recording) on N threads (default\n"
      "2), and writes them to --out (default: the cluster config's replay.demo_file)\n"
      "and FILE.txt. --if-missing: do nothing when FILE already matches the\n"
      "settings (deploy/run_local.sh calls it so before a fresh run). The result does\n"
      "not depend on N. Progress on stderr; exit 0 when the file is written or\n"
      "already matches.");
}

bool parse(int argc, char** argv, Args& a, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") return help = true;
    if (k == "--if-missing") {
      a.if_missing = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "record_demos: %s needs a value (see --help)\n", k.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (k == "--config") a.config = v;
    else if (k == "--train-config") a.train_config = v;
    else if (k == "--cluster-config") a.cluster_config = v;
    else if (k == "--out") a.out = v;
    else if (k == "--threads") {
      a.threads = std::atoi(v.c_str());
      if (a.threads < 1 || a.threads > 64) {
        std::fprintf(stderr, "record_demos: --threads must be 1..64, not '%s'\n", v.c_str());
        return false;
      }
    } else {
      std::fprintf(stderr, "record_demos: unknown option '%s' (see --help)\n", k.c_str());
      return false;
    }
  }
  return true;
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
  return flatslide::cli_main<flatslide::Args>("record_demos", argc, argv, flatslide::parse,
                                              flatslide::print_help, flatslide::run);
}
