// train: the in-process trainer (environment, replay and learner in one
// process) for the paper's method or a baseline (--algo). See --help.
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/train_settings.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

constexpr const char* kDescription =
    "Trains the paper's method (weight-sharing policy, twin Q, TD3) or a baseline\n"
    "(--algo ours|pdqn|mpdqn|qtd3|arbitrary_td3; agent.algorithm) in one process.\n"
    "--config: the world (default deploy/config/default.yaml); --train-config: the\n"
    "learner (default deploy/config/train.yaml). Flags override the file.\n"
    "Writes DIR/metrics.jsonl (episode, update, eval lines), DIR/config.yaml and\n"
    "DIR/train.yaml (what was used) and DIR/checkpoint/. --resume continues from\n"
    "DIR/checkpoint. DIR/best/agent: the weights of the best periodic evaluation\n"
    "(scored on --eval-suite too). Prints the final evaluation as a JSON line:\n"
    "the final weights' figures, then best_* those of the best weights.";

// Flags over the files' settings; unset: the file's value.
struct Overrides {
  std::optional<int64_t> steps, warmup, eval_every, checkpoint_every;
  std::optional<double> minutes, updates_per_step, gamma, actor_lr, critic_lr;
  std::optional<int> objects, targets, batch, eval_episodes, demos, n_step, max_objects;
  std::optional<std::string> out, eval_suite, algo;
  std::optional<bool> layer_norm;
  std::optional<uint64_t> seed;
};

struct Args {
  std::string config, train_config;
  Overrides set;
  bool resume = false, no_progress = false;
};

void declare(cli::Parser& p, Args& a) {
  Overrides& o = a.set;
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", a.train_config, "FILE", "the learner")
      .shows_default("deploy/config/train.yaml");
  p.option("--steps", o.steps, "N", "overrides trainer.env_steps");
  p.option("--minutes", o.minutes, "M", "overrides trainer.wall_minutes");
  p.option("--objects", o.objects, "N", "overrides trainer.objects");
  p.option("--targets", o.targets, "T", "overrides trainer.targets");
  p.option("--out", o.out, "DIR", "overrides trainer.out_dir");
  p.option("--batch", o.batch, "B", "overrides trainer.batch_size");
  p.option("--updates-per-step", o.updates_per_step, "U", "overrides trainer.updates_per_step");
  p.option("--warmup", o.warmup, "N", "overrides trainer.warmup_steps");
  p.option("--eval-every", o.eval_every, "N", "overrides trainer.eval_every_steps");
  p.option("--eval-episodes", o.eval_episodes, "N", "overrides trainer.eval_episodes");
  p.option("--demos", o.demos, "N", "overrides trainer.demo_episodes");
  p.option("--eval-suite", o.eval_suite, "FILE", "overrides trainer.eval_suite");
  p.option("--checkpoint-every", o.checkpoint_every, "N",
           "overrides trainer.checkpoint_every_steps");
  p.option("--n-step", o.n_step, "N", "overrides replay.n_step");
  p.option("--gamma", o.gamma, "G", "overrides replay.gamma");
  p.option("--actor-lr", o.actor_lr, "LR", "overrides agent.actor_lr");
  p.option("--critic-lr", o.critic_lr, "LR", "overrides agent.critic_lr");
  p.option("--layer-norm", o.layer_norm, "0|1", "overrides agent.actor/critic.layer_norm");
  p.option("--seed", o.seed, "S", "overrides the world's seed and agent.seed");
  p.option("--algo", o.algo, "NAME", "overrides agent.algorithm")
      .one_of(cli::split_list(kAlgorithmNames));
  p.option("--max-objects", o.max_objects, "N", "overrides agent.max_objects");
  p.flag("--no-progress", a.no_progress, "no progress line on stderr");
  p.flag("--resume", a.resume, "continue from DIR/checkpoint");
}

template <class T, class U>
void apply(const std::optional<T>& flag, U& field) {
  if (flag) field = *flag;
}

void apply(const Overrides& o, AppConfig& app, TrainSettings& s) {
  TrainerConfig& t = s.trainer;
  apply(o.steps, t.env_steps), apply(o.minutes, t.wall_minutes);
  apply(o.objects, t.objects), apply(o.targets, t.targets), apply(o.out, t.out_dir);
  apply(o.batch, t.batch_size), apply(o.updates_per_step, t.updates_per_step);
  apply(o.warmup, t.warmup_steps), apply(o.eval_every, t.eval_every_steps);
  apply(o.eval_episodes, t.eval_episodes), apply(o.demos, t.demo_episodes);
  apply(o.eval_suite, t.eval_suite), apply(o.checkpoint_every, t.checkpoint_every_steps);
  apply(o.n_step, s.replay.n_step), apply(o.gamma, s.replay.gamma);
  apply(o.actor_lr, s.agent.actor_lr), apply(o.critic_lr, s.agent.critic_lr);
  apply(o.layer_norm, s.agent.actor.layer_norm), apply(o.layer_norm, s.agent.critic.layer_norm);
  apply(o.seed, app.seed), apply(o.seed, s.agent.seed);
  if (o.algo) s.algorithm = *parse_algorithm(*o.algo);  // --algo's choices are its names
  apply(o.max_objects, s.baseline.max_objects);
}

int run(const Args& a) {
  AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  TrainSettings s = load_train_settings(a.train_config.empty() ? default_train_settings_path()
                                                               : a.train_config);
  apply(a.set, app, s);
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
  using namespace flatslide;
  Args a;
  cli::Parser p("train", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
