// evaluate: scores a saved agent (a trainer checkpoint) or the scripted
// expert on the evaluation suites. See --help.
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"
#include "flatslide/weights_codec.h"
#include "flatslide/weights_file.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string config;
  std::string checkpoint;  // <run>/checkpoint; "" = the scripted expert
  std::string weights;     // a weights file (weights_file.h) instead of a checkpoint
  std::vector<std::string> suites = {"r3", "r6", "r9", "c3", "c6", "c9"};
  int episodes = 0;        // per suite, 0 = all
  int from = 0;            // the first scene of each suite scored (0 = the suite's first)
  bool layer_norm = PerObjectTd3Config{}.actor.layer_norm;  // the default agent's
  std::string algo = "ours";
  std::string train_config;  // the run's train.yaml: agent and observation settings
  bool agent_flags = false;  // --algo, --layer-norm or --max-objects given
  int max_objects = BaselineConfig{}.max_objects;
};

constexpr const char* kDescription =
    "Greedy episodes of a trained agent (the agent/ folder of a trainer checkpoint;\n"
    "--layer-norm, --algo (ours|pdqn|mpdqn|qtd3|arbitrary_td3) and --max-objects as\n"
    "it was trained (defaults: the default agent's, --layer-norm 1), or all of them\n"
    "from --train-config, or, when none of these is given, from RUN/train.yaml\n"
    "when the run wrote one) on the suite files deploy/suites/<name>.yaml,\n"
    "or of the scripted expert without --checkpoint. --weights FILE takes the\n"
    "acting networks alone (models/*.weights, tools/export_weights) with the\n"
    "settings of --train-config (default deploy/config/train.yaml). --from K scores scenes\n"
    "K, K+1, ... of each suite with the seeds a whole pass gives them, so parts of a suite\n"
    "scored apart add up to it. Prints one line per suite and a last JSON line with\n"
    "success_<suite> (percent), actions_<suite> (mean over all episodes),\n"
    "actions_success_<suite> (mean over the successful ones) and the counts they come\n"
    "from: episodes_, successes_, action_sum_, success_action_sum_<suite>.";

void declare(cli::Parser& p, Args& a) {
  p.option("--checkpoint", a.checkpoint, "RUN/checkpoint", "the agent; none: the scripted expert");
  p.option("--weights", a.weights, "FILE", "the agent's acting networks instead (models/)");
  p.option("--layer-norm", a.layer_norm, "0|1", "the agent's networks have layer norm");
  p.option("--suites", a.suites, "r3,c3,...", "suite names (deploy/suites/<name>.yaml)");
  p.option("--algo", a.algo, "NAME", "the agent's algorithm")
      .one_of(cli::split_list(kAlgorithmNames));
  p.option("--max-objects", a.max_objects, "N", "the baselines' object slots");
  p.option("--train-config", a.train_config, "RUN/train.yaml", "the agent's settings");
  p.option("--episodes", a.episodes, "N", "episodes per suite, 0 = all");
  p.option("--from", a.from, "K", "the first scene of each suite scored (0: its first)");
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
}

// Scenes from..from+episodes of `suite` (to its end with --episodes 0).
std::vector<Scene> scenes_of(const Suite& suite, const Args& a, const std::string& name) {
  if (a.from < 0 || static_cast<size_t>(a.from) >= suite.scenes.size()) {
    throw std::invalid_argument("--from " + std::to_string(a.from) + ": suite " + name + " has " +
                                std::to_string(suite.scenes.size()) + " scenes (0.." +
                                std::to_string(suite.scenes.size() - 1) + ")");
  }
  const size_t left = suite.scenes.size() - static_cast<size_t>(a.from);
  const size_t n = a.episodes > 0 ? std::min(left, static_cast<size_t>(a.episodes)) : left;
  const auto first = suite.scenes.begin() + a.from;
  return std::vector<Scene>(first, first + static_cast<std::ptrdiff_t>(n));
}

int run(const Args& a) {
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  AgentConfig ac;
  ObservationConfig oc;
  // The run's settings unless the agent is described by flags instead.
  if (!a.weights.empty() && !a.checkpoint.empty()) {
    throw std::invalid_argument("--weights and --checkpoint: give one of them");
  }
  std::string path;
  if (!a.weights.empty()) {
    path = a.train_config.empty() ? default_train_settings_path() : a.train_config;
  } else if (!a.checkpoint.empty() && !(a.agent_flags && a.train_config.empty())) {
    path = checkpoint_train_settings_path(a.checkpoint, a.train_config);
  }
  if (!path.empty()) {
    std::fprintf(stderr, "evaluate: agent settings from %s\n", path.c_str());
    const TrainSettings s = load_train_settings(path);
    ac = s.agent_config();
    oc = s.observation;
  }
  const auto algo = parse_algorithm(a.algo);  // --algo's choices are the names it knows
  if (path.empty()) {
    ac.algorithm = *algo;
    ac.td3.actor.layer_norm = ac.td3.critic.layer_norm = a.layer_norm;
    ac.baseline.max_objects = a.max_objects;
  }
  std::unique_ptr<Agent> agent;
  ScriptedExpert expert;
  if (!a.checkpoint.empty() || !a.weights.empty()) {
    agent = make_agent(ac, oc, app.sim.workspace, app.task, app.sim.primitive);
    if (a.weights.empty()) {
      agent->load(std::filesystem::path(a.checkpoint) / "agent");
    } else {
      unpack_weights(load_weights_file(a.weights), *agent);
    }
  }
  const std::string name = agent ? std::string(algorithm_name(ac.algorithm)) : "expert";
  SlideEnv env({app.sim, app.task, app.reward});
  std::string json = "{\"policy\": \"" + name + "\"";
  for (const std::string& name : a.suites) {
    const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + name + ".yaml");
    const std::vector<Scene> scenes = scenes_of(suite, a, name);
    const uint64_t seed = app.seed + static_cast<uint64_t>(a.from);  // scene i's seed: seed + i
    const EpisodeTally t = agent ? run_agent_episodes(env, *agent, scenes, seed)
                                 : run_episodes(env, expert, scenes, seed);
    const double success = 100.0 * t.success_rate(), mean = t.mean_actions();
    const double mean_success = t.mean_success_actions();
    std::printf(
        "%s: %d episodes, success %.1f%%, actions %.2f (successful episodes %.2f), falls %d "
        "(slid object %d, a target %d), step limits %d\n",
        name.c_str(), t.episodes, success, mean, mean_success, t.falls, t.falls_pushed,
        t.falls_target, t.step_limits);
    char buf[384];
    const char* s = name.c_str();
    std::snprintf(buf, sizeof(buf),
                  ", \"success_%s\": %.1f, \"actions_%s\": %.2f, \"actions_success_%s\": %.2f, "
                  "\"episodes_%s\": %d, \"successes_%s\": %d, \"action_sum_%s\": %d, "
                  "\"success_action_sum_%s\": %d",
                  s, success, s, mean, s, mean_success, s, t.episodes, s, t.successes, s,
                  t.actions, s, t.success_actions);
    json += buf;
  }
  std::printf("%s}\n", json.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("evaluate", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] {
    a.agent_flags = p.given("--layer-norm") || p.given("--algo") || p.given("--max-objects");
    return run(a);
  });
}
