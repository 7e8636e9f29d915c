// train: the in-process trainer (environment, replay and learner in one
// process) for the paper's method. See --help.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "flatslide/app_config.h"
#include "flatslide/trainer.h"

namespace flatslide {
namespace {

void print_help() {
  std::puts(
      "usage: train [--config FILE] [--steps N] [--objects N] [--targets T] [--out DIR]\n"
      "             [--seed S] [--batch B] [--updates-per-step U] [--warmup N]\n"
      "             [--eval-every N] [--eval-episodes N] [--n-step N] [--gamma G]\n"
      "             [--actor-lr LR] [--critic-lr LR] [--layer-norm 0|1] [--demos N]\n"
      "             [--eval-suite deploy/suites/r3.yaml] [--checkpoint-every N]\n"
      "             [--resume]\n"
      "             [--no-progress]\n"
      "\n"
      "Trains the paper's method (weight-sharing policy, twin Q, TD3) in one\n"
      "process on random scenes of N objects, T of them targets, for N env steps.\n"
      "Writes DIR/metrics.jsonl (episode, update and eval lines) and\n"
      "DIR/config.yaml (the config used). Default config deploy/config/default.yaml,\n"
      "default DIR runs/latest. Prints the final evaluation as a JSON line.");
}

struct Args {
  std::string config;
  uint64_t seed = 0;
  bool seed_set = false;
  int n_step = 1;
  double gamma = 0.95;
  OursConfig agent;
  TrainerConfig trainer;
};

bool parse(int argc, char** argv, Args& a, bool& help) {
  TrainerConfig& t = a.trainer;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") return help = true;
    if (k == "--resume") {
      t.resume = true;
      continue;
    }
    if (k == "--no-progress") {
      t.progress = false;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "train: %s needs a value (see --help)\n", k.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (k == "--config") a.config = v;
    else if (k == "--steps") t.env_steps = std::stoll(v);
    else if (k == "--objects") t.objects = std::stoi(v);
    else if (k == "--targets") t.targets = std::stoi(v);
    else if (k == "--out") t.out_dir = v;
    else if (k == "--seed") a.seed = std::stoull(v), a.seed_set = true;
    else if (k == "--batch") t.batch_size = std::stoi(v);
    else if (k == "--updates-per-step") t.updates_per_step = std::stod(v);
    else if (k == "--warmup") t.warmup_steps = std::stoll(v);
    else if (k == "--eval-every") t.eval_every_steps = std::stoll(v);
    else if (k == "--eval-episodes") t.eval_episodes = std::stoi(v);
    else if (k == "--n-step") a.n_step = std::stoi(v);
    else if (k == "--actor-lr") a.agent.actor_lr = std::stod(v);
    else if (k == "--critic-lr") a.agent.critic_lr = std::stod(v);
    else if (k == "--layer-norm") a.agent.actor.layer_norm = a.agent.critic.layer_norm = v == "1";
    else if (k == "--gamma") a.gamma = std::stod(v);
    else if (k == "--demos") t.demo_episodes = std::stoi(v);
    else if (k == "--eval-suite") t.eval_suite = v;
    else if (k == "--checkpoint-every") t.checkpoint_every_steps = std::stoll(v);
    else {
      std::fprintf(stderr, "train: unknown option %s (see --help)\n", k.c_str());
      return false;
    }
  }
  return true;
}

int run(const Args& a) {
  AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  if (a.seed_set) app.seed = a.seed;
  OursConfig agent = a.agent;
  agent.seed = app.seed;
  ReplayConfig replay;
  replay.n_step = a.n_step;
  replay.gamma = a.gamma;
  InProcessTrainer trainer(app, a.trainer, agent, ObservationConfig{}, replay);
  std::ofstream(a.trainer.out_dir + "/config.yaml") << dump_app_config(app);
  const EvalResult r = trainer.run();
  std::printf("{\"eval_episodes\": %d, \"success_rate\": %.4f, \"mean_actions\": %.3f, "
              "\"falls\": %d}\n",
              r.episodes, r.success_rate, r.mean_actions, r.falls);
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  flatslide::Args a;
  bool help = false;
  try {
    if (!flatslide::parse(argc, argv, a, help)) return 2;
    if (help) {
      flatslide::print_help();
      return 0;
    }
    return flatslide::run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train: %s\n", e.what());
    return 1;
  }
}
