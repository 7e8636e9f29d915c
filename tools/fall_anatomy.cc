// fall_anatomy: why a trained agent's greedy episodes end as they do, and
// where its slides that placed or dropped a target aimed. See --help.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string checkpoint;
  std::string suite = "r6";
  int episodes = 100;
  std::string config;
};

constexpr const char* kDescription =
    "Greedy episodes of a trained agent (settings from RUN/train.yaml) on suite\n"
    "deploy/suites/<suite>.yaml. Counts how episodes ended (a fall: what was slid,\n"
    "whether it fell itself, what else fell, how many targets were graspable\n"
    "before), and for every slide of a not-yet-graspable target that made it\n"
    "graspable or dropped it, the aimed margin: the smallest distance (m) of its\n"
    "centroid to a table edge had it moved exactly d along theta (negative: past\n"
    "the edge). Prints the counts and the aimed margins' 10 / 50 / 90th\n"
    "percentiles per outcome (mm).";

void declare(cli::Parser& p, Args& a) {
  p.option("--checkpoint", a.checkpoint, "RUN/checkpoint", "the agent").required();
  p.option("--suite", a.suite, "NAME", "the suite (deploy/suites/<name>.yaml)");
  p.option("--episodes", a.episodes, "N", "episodes, the suite's first scenes");
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
}

// m, centroid p moved by d along angle: its least distance inside the table.
double aimed_margin(const Rect& t, const Pose2& p, const SlideAction& a) {
  const double x = p.x + a.distance * std::cos(a.angle), y = p.y + a.distance * std::sin(a.angle);
  return std::min({x - t.x_min, t.x_max - x, y - t.y_min, t.y_max - y});
}

std::string fall_kind(const TaskStatus& before, const StepResult& r, int k) {
  const ObjectStatus& was = before.objects[size_t(k)];
  int graspable = 0;
  for (const ObjectStatus& o : before.objects) graspable += o.graspable ? 1 : 0;
  std::string s = std::string("fall: slid ") +
                  (!was.target ? "an obstacle" : was.graspable ? "a graspable target" : "a target");
  if (r.status.objects[size_t(k)].fell) s += ", it fell";
  bool target = false, obstacle = false;
  for (size_t j = 0; j < r.status.objects.size(); ++j) {
    if (int(j) == k || !r.status.objects[j].fell) continue;
    (r.status.objects[j].target ? target : obstacle) = true;
  }
  if (target) s += ", another target fell";
  if (obstacle) s += ", an obstacle fell";
  return s + " (" + std::to_string(graspable) + " graspable before)";
}

void print_percentiles(const char* what, std::vector<double> mm) {
  if (mm.empty()) return;
  std::sort(mm.begin(), mm.end());
  const auto at = [&](double q) { return mm[size_t(q * double(mm.size() - 1) + 0.5)]; };
  std::printf("aimed margin, slides that %s a target: %zu, p10 / p50 / p90 %.1f / %.1f / %.1f mm\n",
              what, mm.size(), at(0.1), at(0.5), at(0.9));
}

int run(const Args& a) {
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  const TrainSettings s = load_train_settings(checkpoint_train_settings_path(a.checkpoint, ""));
  auto agent = make_agent(s.agent_config(), s.observation, app.sim.workspace, app.task,
                          app.sim.primitive);
  agent->load(std::filesystem::path(a.checkpoint) / "agent");
  SlideEnv env({app.sim, app.task, app.reward});
  const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + a.suite + ".yaml");
  std::map<std::string, int> ends;
  std::vector<double> placed, dropped;  // mm
  std::mt19937_64 rng;
  for (int i = 0; i < a.episodes && size_t(i) < suite.scenes.size(); ++i) {
    env.reset(suite.scenes[size_t(i)]);
    rng.seed(app.seed + uint64_t(i));  // as evaluate's episodes
    int most_graspable = 0;
    std::string fall;
    while (!env.done()) {
      const TaskStatus before = env.status();
      int graspable = 0;
      for (const ObjectStatus& o : before.objects) graspable += o.graspable ? 1 : 0;
      most_graspable = std::max(most_graspable, graspable);
      const AgentAction act = agent->act(env, Exploration{}, rng);
      if (act.press) throw std::invalid_argument("fall_anatomy reads slides, not presses");
      const int k = act.slide.object;
      const Pose2 start = env.states()[size_t(k)].pose;
      const StepResult r = env.step(act.slide);
      const ObjectStatus& was = before.objects[size_t(k)];
      const ObjectStatus& now = r.status.objects[size_t(k)];
      if (was.target && !was.graspable && (now.graspable || now.fell)) {
        const double mm = 1000 * aimed_margin(env.scene().table.rect(), start, act.slide);
        (now.fell ? dropped : placed).push_back(mm);
      }
      if (r.end == EpisodeEnd::kFell) fall = fall_kind(before, r, k);
    }
    switch (env.end()) {
      case EpisodeEnd::kSuccess: ++ends["success"]; break;
      case EpisodeEnd::kFell: ++ends[fall]; break;
      case EpisodeEnd::kStepLimit:
        ++ends["step limit (at most " + std::to_string(most_graspable) + " graspable)"];
        break;
      default: ++ends[std::string(episode_end_name(env.end()))]; break;
    }
  }
  for (const auto& [what, n] : ends) std::printf("%4d  %s\n", n, what.c_str());
  print_percentiles("made graspable", placed);
  print_percentiles("dropped", dropped);
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("fall_anatomy", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
