// run_episode: runs one episode of a policy on a scene and draws it: one PNG
// per step (the pusher's path drawn), the whole episode on one picture, and
// the masks of the start state. See --help.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/masks.h"
#include "flatslide/random_policy.h"
#include "flatslide/render.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Options {
  std::string config;      // "" = the default config
  std::string scene_path;  // a scene file, or
  std::string suite_path;  // a suite file with
  int index = 0;           // this scene index
  std::string policy = "expert";
  std::string checkpoint;    // a trainer or learner checkpoint: its agent is the policy
  std::string train_config;  // the agent's settings ("" = the default agent)
  uint64_t seed = 1;
  std::string out = "out/episode";
};

constexpr const char* kDescription =
    "Runs one episode and writes to DIR:\n"
    "  step_00.png ...   the scene before the first and after every action, the\n"
    "                    action's pusher path drawn as an arrow\n"
    "  episode.png       the final scene with every path of the episode\n"
    "  masks/            global masks I_o, I_t, I_x, I_g and the egocentric masks\n"
    "                    of the first target, at the start\n"
    "  episode.txt       one line per action\n"
    "--checkpoint: the greedy agent of a checkpoint (RUN/checkpoint/agent, as\n"
    "evaluate) instead of --policy, with the settings of --train-config, else of\n"
    "RUN/train.yaml, else the defaults. The scene: --scene, else scene --index of\n"
    "--suite. Exit 0 on success, 3 on failure.";

void declare(cli::Parser& p, Options& o) {
  p.option("--config", o.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--scene", o.scene_path, "FILE", "a scene file");
  p.option("--suite", o.suite_path, "FILE", "a suite file")
      .shows_default("deploy/suites/c6.yaml");
  p.option("--index", o.index, "I", "the scene of the suite");
  p.option("--policy", o.policy, "NAME", "the policy without --checkpoint")
      .one_of({"expert", "random"});
  p.option("--checkpoint", o.checkpoint, "RUN/checkpoint", "a trained agent as the policy");
  p.option("--train-config", o.train_config, "FILE", "the agent's settings");
  p.option("--seed", o.seed, "S", "the episode's seed");
  p.option("--out", o.out, "DIR", "where the pictures go");
}

Scene load_scene(const Options& o) {
  if (!o.scene_path.empty()) return load_scene_file(o.scene_path);
  const std::string path =
      o.suite_path.empty() ? repository_root() + "/deploy/suites/c6.yaml" : o.suite_path;
  const Suite suite = load_suite_file(path);
  if (o.index < 0 || o.index >= static_cast<int>(suite.scenes.size())) {
    throw std::invalid_argument(path + ": --index " + std::to_string(o.index) +
                                " out of range [0, " + std::to_string(suite.scenes.size()) +
                                ")");
  }
  return suite.scenes[o.index];
}

// The scene with every object at its current pose.
Scene posed(const Scene& scene, const std::vector<ObjectState>& states) {
  Scene s = scene;
  for (size_t i = 0; i < s.objects.size(); ++i) s.objects[i].pose = states[i].pose;
  return s;
}

void draw(const std::string& file, const Scene& scene, const std::vector<ObjectState>& states,
          const WorkspaceConfig& workspace, const std::vector<PusherPath>& paths,
          const std::string& title) {
  RenderOptions r;
  r.workspace = workspace;
  r.paths = paths;
  r.title = title;
  for (const ObjectState& s : states) r.fallen.push_back(s.fell);
  cv::imwrite(file, render_scene(posed(scene, states), r));
}

// A learned agent, greedy, behind the Policy interface. Slide agents only:
// ArbitraryTD3's press-and-drag actions have no object to name.
class GreedyAgent : public Policy {
 public:
  explicit GreedyAgent(std::unique_ptr<Agent> agent) : agent_(std::move(agent)) {}
  void begin_episode(const SlideEnv&, uint64_t episode_seed) override { rng_.seed(episode_seed); }
  SlideAction act(const SlideEnv& env) override {
    const AgentAction a = agent_->act(env, Exploration{}, rng_);
    if (a.press) throw std::invalid_argument("run_episode: press-and-drag agents are not drawn");
    return a.slide;
  }
  std::string_view name() const override { return algorithm_name(agent_->algorithm()); }

 private:
  std::unique_ptr<Agent> agent_;
  std::mt19937_64 rng_;
};

std::unique_ptr<Policy> make_policy(const Options& o, const AppConfig& app) {
  if (!o.checkpoint.empty()) {
    const TrainSettings s =
        load_checkpoint_train_settings(o.checkpoint, o.train_config, "run_episode");
    auto agent = make_agent(s.agent_config(), s.observation, app.sim.workspace, app.task,
                            app.sim.primitive);
    agent->load(std::filesystem::path(o.checkpoint) / "agent");
    return std::make_unique<GreedyAgent>(std::move(agent));
  }
  if (o.policy == "random") return std::make_unique<RandomPolicy>(o.seed);
  return std::make_unique<ScriptedExpert>();
}

int run(const Options& o) {
  const AppConfig app = load_app_config(o.config.empty() ? default_app_config_path() : o.config);
  const Scene scene = load_scene(o);
  std::filesystem::create_directories(o.out + "/masks");
  const WorkspaceConfig& ws = app.sim.workspace;
  std::unique_ptr<Policy> policy = make_policy(o, app);
  const std::string who(policy->name());
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(scene);
  int first_target = 0;
  while (first_target + 1 < static_cast<int>(scene.objects.size()) &&
         !scene.objects[first_target].target) {
    ++first_target;
  }
  save_masks_png(o.out + "/masks", env.scene(), env.states(), MaskConfig{}, ws, first_target);

  std::FILE* log = std::fopen((o.out + "/episode.txt").c_str(), "w");
  char name[64];
  std::vector<PusherPath> paths;
  std::vector<ObjectState> last = env.states();
  draw(o.out + "/step_00.png", scene, last, ws, {}, "start: " + who);
  auto observer = [&](const SlideAction& a, const StepResult& r) {
    paths.push_back({r.primitive.path_start, r.primitive.path_end});
    char line[256];
    std::snprintf(line, sizeof(line),
                  "step %d: object %d d=%.3f m theta=%.2f rad -> reward %.2f (sparse %.0f, "
                  "extra %.2f), %s%s",
                  env.steps(), a.object, r.primitive.executed_distance, a.angle, r.reward.total,
                  r.reward.sparse, r.reward.extra, std::string(episode_end_name(r.end)).c_str(),
                  r.primitive.executed ? "" : " (rejected)");
    std::puts(line);
    std::fprintf(log, "%s\n", line);
    std::snprintf(name, sizeof(name), "/step_%02d.png", env.steps());
    draw(o.out + name, scene, r.states, ws, {paths.back()}, line);
    last = r.states;
  };
  const EpisodeSummary summary = run_episode(env, *policy, scene, o.seed, observer);
  const std::string result = std::string(episode_end_name(summary.end)) + " after " +
                             std::to_string(summary.actions) + " actions";
  std::printf("%s; pictures in %s\n", result.c_str(), o.out.c_str());
  std::fprintf(log, "%s\n", result.c_str());
  std::fclose(log);
  draw(o.out + "/episode.png", scene, last, ws, paths, who + ": " + result);
  return summary.success() ? 0 : 3;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("run_episode", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
