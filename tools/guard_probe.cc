// guard_probe: what the table guard does to long straight slides of targets
// at the graspable edges. See --help.
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include "flatslide/app_config.h"
#include "flatslide/env.h"
#include "flatslide/scene_file.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Args {
  std::string suite = "r3";
  double edge_margin = -1;   // m, negative: the config's
  std::optional<bool> guard;  // unset: the config's
  std::string config;
};

constexpr const char* kDescription =
    "From the start state of every scene of deploy/suites/<suite>.yaml, slides\n"
    "each target d_max straight at each graspable edge (one slide per target and\n"
    "edge, from the start each time) with the table guard as configured or as\n"
    "--guard / --edge-margin (m) say. Counts the outcomes of the slid target\n"
    "(graspable; fell; another object fell; on the table but the centroid short\n"
    "of task.com_margin; otherwise not graspable: the slide did not reach the\n"
    "edge or a neighbour stopped it) and the object's mean lag behind the pad's\n"
    "path end along the slide (mm), over the slides where nothing fell.";

void declare(cli::Parser& p, Args& a) {
  p.option("--suite", a.suite, "NAME", "the suite (deploy/suites/<name>.yaml)");
  p.option("--edge-margin", a.edge_margin, "M",
           "the guard's edge margin (m), negative: the config's");
  p.option("--guard", a.guard, "0|1", "the table guard off or on").shows_default("the config's");
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
}

std::string outcome(const StepResult& r, size_t k) {
  const ObjectStatus& o = r.status.objects[k];
  if (o.fell) return "the slid target fell";
  if (r.status.any_fell) return "another object fell";
  if (o.graspable) return "graspable";
  if (!o.com_inside) return "centroid short of com_margin";
  return "not graspable otherwise";
}

int run(const Args& a) {
  AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  PrimitiveConfig& p = app.sim.primitive;
  if (a.edge_margin >= 0) p.edge_margin = a.edge_margin;
  if (a.guard) p.keep_on_table = *a.guard;
  SlideEnv env({app.sim, app.task, app.reward});
  const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + a.suite + ".yaml");
  std::map<std::string, int> counts;
  double lag_sum = 0;
  int lags = 0;
  for (const Scene& scene : suite.scenes) {
    for (int e = 0; e < 4; ++e) {
      if (!scene.table.graspable[size_t(e)]) continue;
      Vec2 n;
      double c;
      edge_line(scene.table, Edge(e), n, c);
      for (size_t k = 0; k < scene.objects.size(); ++k) {
        if (!scene.objects[k].target) continue;
        env.reset(scene);
        if (env.done()) continue;
        const StepResult r = env.step(SlideAction{int(k), p.d_max, std::atan2(n.y, n.x)});
        ++counts[outcome(r, k)];
        if (r.status.any_fell || !r.primitive.executed) continue;
        const Pose2 p1 = r.states[k].pose;
        lag_sum += dot(r.primitive.path_end - Vec2{p1.x, p1.y}, n);  // pad end ahead of the centroid
        ++lags;
      }
    }
  }
  std::printf("guard %s, edge_margin %.4f m, suite %s\n", p.keep_on_table ? "on" : "off",
              p.edge_margin, a.suite.c_str());
  for (const auto& [what, n] : counts) std::printf("%4d  %s\n", n, what.c_str());
  if (lags > 0) {
    std::printf("mean lag behind the pad along the slide: %.2f mm\n", 1000 * lag_sum / lags);
  }
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("guard_probe", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
