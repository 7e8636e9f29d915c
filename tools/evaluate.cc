// evaluate: scores a saved agent (a trainer checkpoint) or the scripted
// expert on the evaluation suites. See --help.
#include <cstdio>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"

#include "cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string config;
  std::string checkpoint;  // <run>/checkpoint; "" = the scripted expert
  std::string suites = "r3,r6,r9,c3,c6,c9";
  int episodes = 0;        // per suite, 0 = all
  bool layer_norm = PerObjectTd3Config{}.actor.layer_norm;  // the default agent's
  std::string algo = "ours";
  std::string train_config;  // the run's train.yaml: agent and observation settings
  bool agent_flags = false;  // --algo, --layer-norm or --max-objects given
  int max_objects = BaselineConfig{}.max_objects;
};

void print_help() {
  std::puts(
      "usage: evaluate [--checkpoint RUN/checkpoint] [--layer-norm 0|1] [--suites r3,c3,...]\n"
      "                [--algo NAME] [--max-objects N] [--train-config RUN/train.yaml]\n"
      "                [--episodes N] [--config FILE] [--help]\n"
      "\n"
      "Greedy episodes of a trained agent (the agent/ folder of a trainer checkpoint;\n"
      "--layer-norm, --algo (ours|pdqn|mpdqn|qtd3|arbitrary_td3) and --max-objects as\n"
      "it was trained (defaults: the default agent's, --layer-norm 1), or all of them\n"
      "from --train-config, or, when none of these is given, from RUN/train.yaml\n"
      "when the run wrote one) on the suite files deploy/suites/<name>.yaml,\n"
      "or of the scripted expert without --checkpoint. Prints one line per suite and\n"
      "a last JSON line with success_<suite> (percent) and actions_<suite>.");
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

bool parse(int argc, char** argv, Args& a, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") return help = true;
    if (i + 1 >= argc) {
      std::fprintf(stderr, "evaluate: %s needs a value (see --help)\n", k.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (k == "--config") a.config = v;
    else if (k == "--checkpoint") a.checkpoint = v;
    else if (k == "--suites") a.suites = v;
    else if (k == "--episodes") a.episodes = std::stoi(v);
    else if (k == "--layer-norm") a.layer_norm = v == "1";
    else if (k == "--algo") a.algo = v;
    else if (k == "--max-objects") a.max_objects = std::stoi(v);
    else if (k == "--train-config") a.train_config = v;
    else {
      std::fprintf(stderr, "evaluate: unknown option %s (see --help)\n", k.c_str());
      return false;
    }
    if (k == "--layer-norm" || k == "--algo" || k == "--max-objects") a.agent_flags = true;
  }
  return true;
}

int run(const Args& a) {
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  AgentConfig ac;
  ObservationConfig oc;
  // The run's settings unless the agent is described by flags instead.
  const std::string path =
      a.checkpoint.empty() || (a.agent_flags && a.train_config.empty())
          ? ""
          : checkpoint_train_settings_path(a.checkpoint, a.train_config);
  if (!path.empty()) {
    std::fprintf(stderr, "evaluate: agent settings from %s\n", path.c_str());
    const TrainSettings s = load_train_settings(path);
    ac = s.agent_config();
    oc = s.observation;
  }
  const auto algo = parse_algorithm(a.algo);
  if (!algo) throw std::invalid_argument("--algo " + a.algo + ": expected one of " +
                                         kAlgorithmNames);
  if (path.empty()) {
    ac.algorithm = *algo;
    ac.td3.actor.layer_norm = ac.td3.critic.layer_norm = a.layer_norm;
    ac.baseline.max_objects = a.max_objects;
  }
  std::unique_ptr<Agent> agent;
  ScriptedExpert expert;
  if (!a.checkpoint.empty()) {
    agent = make_agent(ac, oc, app.sim.workspace, app.task, app.sim.primitive);
    agent->load(std::filesystem::path(a.checkpoint) / "agent");
  }
  const std::string name = agent ? std::string(algorithm_name(ac.algorithm)) : "expert";
  SlideEnv env({app.sim, app.task, app.reward});
  std::string json = "{\"policy\": \"" + name + "\"";
  for (const std::string& name : split(a.suites)) {
    const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + name + ".yaml");
    std::vector<Scene> scenes = suite.scenes;
    if (a.episodes > 0 && static_cast<size_t>(a.episodes) < scenes.size()) {
      scenes.resize(a.episodes);
    }
    const EpisodeTally t = agent ? run_agent_episodes(env, *agent, scenes, app.seed)
                                 : run_episodes(env, expert, scenes, app.seed);
    const double success = 100.0 * t.success_rate(), mean = t.mean_actions();
    std::printf(
        "%s: %d episodes, success %.1f%%, actions %.2f, falls %d (slid object %d, a target %d), "
        "step limits %d\n",
        name.c_str(), t.episodes, success, mean, t.falls, t.falls_pushed, t.falls_target,
        t.step_limits);
    char buf[128];
    std::snprintf(buf, sizeof(buf), ", \"success_%s\": %.1f, \"actions_%s\": %.2f", name.c_str(),
                  success, name.c_str(), mean);
    json += buf;
  }
  std::printf("%s}\n", json.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  return flatslide::cli_main<flatslide::Args>("evaluate", argc, argv, flatslide::parse,
                                               flatslide::print_help, flatslide::run);
}
