// train: the in-process trainer (environment, replay and learner in one
// process) for the paper's method or a baseline (--algo). See --help.
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/train_settings.h"

#include "cli.h"

namespace flatslide {
namespace {

void print_help() {
  std::puts(
      "usage: train [--config FILE] [--train-config FILE] [flags...] [--resume] [--help]\n"
      "\n"
      "Trains the paper's method (weight-sharing policy, twin Q, TD3) or a baseline\n"
      "(--algo ours|pdqn|mpdqn|qtd3|arbitrary_td3; agent.algorithm) in one process.\n"
      "--config: the world (default deploy/config/default.yaml); --train-config: the\n"
      "learner (default deploy/config/train.yaml). Flags override the file:\n"
      "  --steps N --minutes M --objects N --targets T --out DIR --batch B --updates-per-step U\n"
      "  --warmup N --eval-every N --eval-episodes N --demos N --eval-suite FILE\n"
      "  --checkpoint-every N --n-step N --gamma G --actor-lr LR --critic-lr LR\n"
      "  --layer-norm 0|1 --seed S --algo NAME --max-objects N --no-progress\n"
      "Writes DIR/metrics.jsonl (episode, update, eval lines), DIR/config.yaml and\n"
      "DIR/train.yaml (what was used) and DIR/checkpoint/. --resume continues from\n"
      "DIR/checkpoint. DIR/best/agent: the weights of the best periodic evaluation\n"
      "(scored on --eval-suite too). Prints the final evaluation as a JSON line:\n"
      "the final weights' figures, then best_* those of the best weights.");
}

struct Args {
  std::string config, train_config;
  std::vector<std::pair<std::string, std::string>> overrides;  // flag, value
  bool resume = false, no_progress = false;
};

bool parse(int argc, char** argv, Args& a, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") return help = true;
    if (k == "--resume" || k == "--no-progress") {
      (k == "--resume" ? a.resume : a.no_progress) = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "train: %s needs a value (see --help)\n", k.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (k == "--config") a.config = v;
    else if (k == "--train-config") a.train_config = v;
    else a.overrides.push_back({k, v});
  }
  return true;
}

Algorithm algorithm_or_throw(const std::string& name) {
  if (auto a = parse_algorithm(name)) return *a;
  throw std::invalid_argument("--algo " + name + ": expected one of " + kAlgorithmNames);
}

// Applies one flag; false when the flag is unknown.
bool apply(const std::string& k, const std::string& v, AppConfig& app, TrainSettings& s) {
  TrainerConfig& t = s.trainer;
  if (k == "--steps") t.env_steps = std::stoll(v);
  else if (k == "--minutes") t.wall_minutes = std::stod(v);
  else if (k == "--objects") t.objects = std::stoi(v);
  else if (k == "--targets") t.targets = std::stoi(v);
  else if (k == "--out") t.out_dir = v;
  else if (k == "--batch") t.batch_size = std::stoi(v);
  else if (k == "--updates-per-step") t.updates_per_step = std::stod(v);
  else if (k == "--warmup") t.warmup_steps = std::stoll(v);
  else if (k == "--eval-every") t.eval_every_steps = std::stoll(v);
  else if (k == "--eval-episodes") t.eval_episodes = std::stoi(v);
  else if (k == "--demos") t.demo_episodes = std::stoi(v);
  else if (k == "--eval-suite") t.eval_suite = v;
  else if (k == "--checkpoint-every") t.checkpoint_every_steps = std::stoll(v);
  else if (k == "--n-step") s.replay.n_step = std::stoi(v);
  else if (k == "--gamma") s.replay.gamma = std::stod(v);
  else if (k == "--actor-lr") s.agent.actor_lr = std::stod(v);
  else if (k == "--critic-lr") s.agent.critic_lr = std::stod(v);
  else if (k == "--layer-norm") s.agent.actor.layer_norm = s.agent.critic.layer_norm = v == "1";
  else if (k == "--seed") app.seed = s.agent.seed = std::stoull(v);
  else if (k == "--algo") s.algorithm = algorithm_or_throw(v);
  else if (k == "--max-objects") s.baseline.max_objects = std::stoi(v);
  else return false;
  return true;
}

int run(const Args& a) {
  AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  TrainSettings s = load_train_settings(a.train_config.empty() ? default_train_settings_path()
                                                               : a.train_config);
  for (const auto& [k, v] : a.overrides) {
    if (!apply(k, v, app, s)) {
      std::fprintf(stderr, "train: unknown option %s (see --help)\n", k.c_str());
      return 2;
    }
  }
  s.trainer.resume = a.resume;
  if (a.no_progress) s.trainer.progress = false;
  InProcessTrainer trainer(app, s.trainer, s.agent_config(), s.observation, s.replay);
  std::ofstream(s.trainer.out_dir + "/config.yaml") << dump_app_config(app);
  std::ofstream(s.trainer.out_dir + "/train.yaml") << dump_train_settings(s);
  const EvalResult r = trainer.run();
  const BestResult best = trainer.best();
  std::printf("{\"eval_episodes\": %d, \"success_rate\": %.4f, \"mean_actions\": %.3f, "
              "\"falls\": %d, \"best_env_steps\": %lld, \"best_eval_success_rate\": %.4f",
              r.episodes, r.success_rate, r.mean_actions, r.falls, (long long)best.env_steps,
              best.eval_success_rate);
  if (best.suite) {
    std::printf(", \"best_success_rate\": %.4f, \"best_mean_actions\": %.3f, \"best_falls\": %d",
                best.suite->success_rate, best.suite->mean_actions, best.suite->falls);
  }
  std::printf("}\n");
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  return flatslide::cli_main<flatslide::Args>("train", argc, argv, flatslide::parse,
                                               flatslide::print_help, flatslide::run);
}
