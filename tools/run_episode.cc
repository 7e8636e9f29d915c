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
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/masks.h"
#include "flatslide/random_policy.h"
#include "flatslide/render.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"

#include "cli.h"

namespace flatslide {
namespace {

struct Options {
  std::string config;      // "" = the default config
  std::string scene_path;  // a scene file, or
  std::string suite_path;  // a suite file with
  int index = 0;           // this scene index
  std::string policy = "expert";
  uint64_t seed = 1;
  std::string out = "out/episode";
};

void print_help() {
  std::puts(
      "usage: run_episode [--config FILE] (--scene FILE | --suite FILE [--index I])\n"
      "                   [--policy expert|random] [--seed S] [--out DIR] [--help]\n"
      "\n"
      "Runs one episode and writes to DIR (default out/episode):\n"
      "  step_00.png ...   the scene before the first and after every action, the\n"
      "                    action's pusher path drawn as an arrow\n"
      "  episode.png       the final scene with every path of the episode\n"
      "  masks/            global masks I_o, I_t, I_x, I_g and the egocentric masks\n"
      "                    of the first target, at the start\n"
      "  episode.txt       one line per action\n"
      "Default scene: deploy/suites/c6.yaml, index 0. Default config:\n"
      "deploy/config/default.yaml.");
}

bool parse(int argc, char** argv, Options& o, bool& help) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      help = true;
      return true;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "run_episode: %s needs a value (see --help)\n", a.c_str());
      return false;
    }
    const std::string v = argv[++i];
    if (a == "--config") o.config = v;
    else if (a == "--scene") o.scene_path = v;
    else if (a == "--suite") o.suite_path = v;
    else if (a == "--index") o.index = std::stoi(v);
    else if (a == "--policy") o.policy = v;
    else if (a == "--seed") o.seed = std::stoull(v);
    else if (a == "--out") o.out = v;
    else {
      std::fprintf(stderr, "run_episode: unknown option %s (see --help)\n", a.c_str());
      return false;
    }
  }
  if (o.policy != "expert" && o.policy != "random") {
    std::fprintf(stderr, "run_episode: --policy must be expert or random, got %s\n",
                 o.policy.c_str());
    return false;
  }
  return true;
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

std::unique_ptr<Policy> make_policy(const Options& o) {
  if (o.policy == "random") return std::make_unique<RandomPolicy>(o.seed);
  return std::make_unique<ScriptedExpert>();
}

int run(const Options& o) {
  const AppConfig app = load_app_config(o.config.empty() ? default_app_config_path() : o.config);
  const Scene scene = load_scene(o);
  std::filesystem::create_directories(o.out + "/masks");
  const WorkspaceConfig& ws = app.sim.workspace;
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
  draw(o.out + "/step_00.png", scene, last, ws, {}, "start: " + std::string(o.policy));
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
  std::unique_ptr<Policy> policy = make_policy(o);
  const EpisodeSummary summary = run_episode(env, *policy, scene, o.seed, observer);
  const std::string result = std::string(episode_end_name(summary.end)) + " after " +
                             std::to_string(summary.actions) + " actions";
  std::printf("%s; pictures in %s\n", result.c_str(), o.out.c_str());
  std::fprintf(log, "%s\n", result.c_str());
  std::fclose(log);
  draw(o.out + "/episode.png", scene, last, ws, paths, o.policy + ": " + result);
  return summary.success() ? 0 : 3;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  return flatslide::cli_main<flatslide::Options>("run_episode", argc, argv, flatslide::parse,
                                               flatslide::print_help, flatslide::run);
}
