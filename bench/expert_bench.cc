// Success rate and action count of a policy (scripted expert or uniform
// random) on the evaluation suites, the paper's Table 1 metrics.
//
// Per suite it prints: success rate (percent of episodes), mean actions over
// all episodes and over successful ones, falls, step-limit and unstable
// endings, wall time and look-ahead primitives per action. The last line is
// one JSON object: success_<suite> (percent) and actions_<suite> (mean
// actions per episode over ALL episodes), plus actions_success_<suite>.
//
// Usage: expert_bench --help
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/cli.h"
#include "flatslide/expert.h"
#include "flatslide/random_policy.h"
#include "flatslide/rollout.h"
#include "flatslide/scene_file.h"

namespace flatslide {
namespace {

struct Options {
  std::string suites_dir = FLATSLIDE_SOURCE_DIR "/deploy/suites";
  std::string config = FLATSLIDE_SOURCE_DIR "/deploy/config/default.yaml";
  std::vector<std::string> suites = {"r3", "r6", "r9", "c3", "c6", "c9"};
  int episodes = 100;  // per suite, at most the suite's size
  int first = 0;       // index of the first scene run
  std::string policy = "expert";
  uint64_t seed = 1;
  int max_candidates = ExpertConfig{}.max_candidates;
  bool trace = false;  // print every expert decision to stderr
};

struct Figures {
  std::string suite;
  int episodes = 0, successes = 0, falls = 0, step_limits = 0, unstable = 0;
  long actions = 0, success_actions = 0;
  double wall_s = 0;
  long simulated = 0;  // look-ahead primitives (expert only)
  double success_pct() const { return episodes ? 100.0 * successes / episodes : 0; }
  double mean_actions() const { return episodes ? double(actions) / episodes : 0; }
  double mean_success_actions() const {
    return successes ? double(success_actions) / successes : 0;
  }
};

void declare(cli::Parser& p, Options& o) {
  p.option("--suites-dir", o.suites_dir, "DIR", "suite files");
  p.option("--suites", o.suites, "LIST", "comma-separated suite names");
  p.option("--episodes", o.episodes, "N", "episodes per suite, the first N scenes").min(1);
  p.option("--first", o.first, "I", "start at scene I").min(0);
  p.option("--policy", o.policy, "NAME", "the policy").one_of({"expert", "random"});
  p.option("--config", o.config, "FILE", "app config for sim/task/reward");
  p.option("--seed", o.seed, "S", "base episode seed");
  p.option("--max-candidates", o.max_candidates, "K", "expert look-ahead candidates per action")
      .min(1);
  p.flag("--trace", o.trace, "print every expert decision to stderr");
}

void tally(Figures& f, const EpisodeSummary& e) {
  ++f.episodes;
  f.actions += e.actions;
  if (e.success()) {
    ++f.successes;
    f.success_actions += e.actions;
  }
  if (e.end == EpisodeEnd::kFell) ++f.falls;
  if (e.end == EpisodeEnd::kStepLimit) ++f.step_limits;
  if (e.end == EpisodeEnd::kUnstable) ++f.unstable;
}

Figures run_suite(const std::string& name, const Options& o, const EnvConfig& env_config) {
  const Suite suite = load_suite_file(o.suites_dir + "/" + name + ".yaml");
  ExpertConfig ec;
  ec.max_candidates = o.max_candidates;
  ec.seed = o.seed;
  ScriptedExpert expert(ec);
  RandomPolicy random(o.seed);
  Policy& policy = o.policy == "expert" ? static_cast<Policy&>(expert) : random;
  SlideEnv env(env_config);
  Figures f;
  f.suite = name;
  const auto t0 = std::chrono::steady_clock::now();
  const int end = std::min<int>(o.first + o.episodes, static_cast<int>(suite.scenes.size()));
  for (int i = o.first; i < end; ++i) {
    StepObserver trace;
    if (o.trace && o.policy == "expert") {
      trace = [&](const SlideAction& a, const StepResult& r) {
        const ExpertDecision& d = expert.last_decision();
        int grasp = 0;
        for (const ObjectStatus& s : r.status.objects) grasp += s.graspable;
        for (size_t k = 0; k < r.status.objects.size(); ++k) {
          const ObjectStatus& s = r.status.objects[k];
          if (!s.target) continue;
          std::fprintf(stderr, "   target %zu at (%.4f, %.4f) over x_max %.2f y_max %.2f com_inside %d "
                       "reachable %d\n", k, r.states[k].pose.x, r.states[k].pose.y,
                       s.overhang_past[1], s.overhang_past[3], s.com_inside, s.reachable);
        }
        std::fprintf(stderr, "%s#%d step %d: k %d d %.3f th %.2f  %s prior %.2f score %.2f "
                     "(%d/%d sim)  graspable %d  end %s\n", name.c_str(), i, env.steps(),
                     a.object, a.distance, a.angle, d.kind.c_str(), d.prior, d.score,
                     d.simulated, d.proposals, grasp,
                     std::string(episode_end_name(r.end)).c_str());
      };
    }
    tally(f, run_episode(env, policy, suite.scenes[i], o.seed * 1000003 + i, trace));
  }
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.simulated = expert.simulated();
  return f;
}

void print(const Figures& f) {
  std::printf(
      "%-3s  episodes %3d  success %5.1f%%  actions/episode %.2f (all)  %.2f (successful)  "
      "falls %d  step-limit %d  unstable %d  time %.1f s (%.0f ms/action, %.1f look-ahead "
      "primitives/action)\n",
      f.suite.c_str(), f.episodes, f.success_pct(), f.mean_actions(), f.mean_success_actions(),
      f.falls, f.step_limits, f.unstable, f.wall_s,
      f.actions ? 1000 * f.wall_s / f.actions : 0.0,
      f.actions ? double(f.simulated) / f.actions : 0.0);
  std::fflush(stdout);
}

std::string json(const std::vector<Figures>& all, const std::string& policy) {
  std::ostringstream os;
  os << "{\"policy\": \"" << policy << "\"";
  char buf[128];
  for (const Figures& f : all) {
    std::snprintf(buf, sizeof buf, ", \"success_%s\": %.1f", f.suite.c_str(), f.success_pct());
    os << buf;
  }
  for (const Figures& f : all) {
    std::snprintf(buf, sizeof buf, ", \"actions_%s\": %.2f", f.suite.c_str(), f.mean_actions());
    os << buf;
  }
  for (const Figures& f : all) {
    std::snprintf(buf, sizeof buf, ", \"actions_success_%s\": %.2f", f.suite.c_str(),
                  f.mean_success_actions());
    os << buf;
  }
  os << "}";
  return os.str();
}

int run(const Options& o) {
  if (o.suites.empty()) throw cli::UsageError("--suites: no suite named");
  const AppConfig app = load_app_config(o.config);
  const EnvConfig env_config{app.sim, app.task, app.reward};
  std::printf("policy %s, max_steps %d, success in percent of episodes; actions = mean per "
              "episode\n", o.policy.c_str(), app.task.max_steps);
  std::vector<Figures> all;
  for (const std::string& name : o.suites) {
    all.push_back(run_suite(name, o, env_config));
    print(all.back());
  }
  std::printf("%s\n", json(all, o.policy).c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("expert_bench", "A policy's success rate and actions on the evaluation suites.");
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
