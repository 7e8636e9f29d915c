// evaluate: scores a saved agent (a trainer checkpoint) or the scripted
// expert on the evaluation suites. See --help.
#include <cstdio>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "flatslide/agent_policy.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"

#include "cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string config;
  std::string checkpoint;  // <run>/checkpoint; "" = the scripted expert
  std::string suites = "r3,r6,r9,c3,c6,c9";
  int episodes = 0;        // per suite, 0 = all
  bool layer_norm = false;
};

void print_help() {
  std::puts(
      "usage: evaluate [--checkpoint RUN/checkpoint] [--layer-norm 0|1] [--suites r3,c3,...]\n"
      "                [--episodes N] [--config FILE] [--help]\n"
      "\n"
      "Greedy episodes of a trained agent (the agent/ folder of a trainer checkpoint;\n"
      "--layer-norm as it was trained) on the suite files deploy/suites/<name>.yaml,\n"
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
    else {
      std::fprintf(stderr, "evaluate: unknown option %s (see --help)\n", k.c_str());
      return false;
    }
  }
  return true;
}

int run(const Args& a) {
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  ObservationBuilder obs(ObservationConfig{}, app.sim.workspace, app.task);
  OursConfig oc;
  oc.actor.layer_norm = oc.critic.layer_norm = a.layer_norm;
  OursAgent agent(obs.object_dim(), oc, app.sim.primitive);
  std::unique_ptr<Policy> policy;
  if (a.checkpoint.empty()) {
    policy = std::make_unique<ScriptedExpert>();
  } else {
    agent.load(std::filesystem::path(a.checkpoint) / "agent");
    policy = std::make_unique<AgentPolicy>(agent, obs);
  }
  SlideEnv env({app.sim, app.task, app.reward});
  std::string json = "{\"policy\": \"" + std::string(policy->name()) + "\"";
  for (const std::string& name : split(a.suites)) {
    const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + name + ".yaml");
    std::vector<Scene> scenes = suite.scenes;
    if (a.episodes > 0 && static_cast<size_t>(a.episodes) < scenes.size()) {
      scenes.resize(a.episodes);
    }
    const EpisodeTally t = run_episodes(env, *policy, scenes, app.seed);
    const double success = 100.0 * t.success_rate(), mean = t.mean_actions();
    std::printf("%s: %d episodes, success %.1f%%, actions %.2f, falls %d\n", name.c_str(),
                t.episodes, success, mean, t.falls);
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
