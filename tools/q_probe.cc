// q_probe: what a learned "ours" agent thinks at the start of suite scenes:
// every object's proposal (d, theta) with its Q1, the object it would slide,
// and Q1 of the scripted expert's first action. Tells a bad choice of the
// actor (poor proposals, the expert's action rated higher) from one of the
// critic (the expert's action rated as low as everything else). See --help.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/per_object_td3_learner.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

struct Options {
  std::string checkpoint;    // RUN/checkpoint (required)
  std::string suite = "deploy/suites/r3.yaml";
  int first = 0;             // first scene index
  int count = 8;             // scenes
  std::string config;        // world config ("" = default)
  std::string train_config;  // agent settings ("" = default agent)
};

constexpr const char* kDescription =
    "For scenes I .. I+N-1 of the suite, at the start state: each object's proposal\n"
    "(d m, theta rad, table frame) and Q1 of it (nan: not slidable), T marking\n"
    "targets; the object the greedy agent slides; and the scripted expert's first\n"
    "action with Q1 of it. The agent is the paper's method (agent.algorithm ours)\n"
    "with the settings of --train-config, else of RUN/train.yaml, else the defaults.";

void declare(cli::Parser& p, Options& o) {
  p.option("--checkpoint", o.checkpoint, "RUN/checkpoint", "the agent").required();
  p.option("--suite", o.suite, "FILE", "the suite file");
  p.option("--first", o.first, "I", "first scene index");
  p.option("--count", o.count, "N", "scenes");
  p.option("--config", o.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", o.train_config, "FILE", "the agent's settings")
      .shows_default("RUN/train.yaml, else the defaults");
}

// Q1 of one slide of object k in the state whose columns are xs.
float q1_of(PerObjectTd3Agent& agent, const nn::CRef<float>& xs, const SlideAction& a) {
  float a_d = 0, a_theta = 0;
  agent.encode(a.distance, a.angle, a_d, a_theta);
  nn::Mat<float> extra(3, 1);
  const float pi = std::numbers::pi_v<float>;
  extra << a_d, std::cos(pi * a_theta), std::sin(pi * a_theta);
  const std::vector<int> offsets = {0, static_cast<int>(xs.cols())}, query = {a.object};
  return agent.critic(0).forward(xs, offsets, query, extra)(0, 0);
}

void probe(PerObjectTd3Learner& learner, SlideEnv& env, const Scene& scene, int index) {
  env.reset(scene);
  const int n = static_cast<int>(env.states().size());
  const int dim = learner.observations().object_dim();
  std::vector<float> cols(static_cast<size_t>(n) * dim);
  learner.observations().build(env.scene(), env.states(), cols.data());
  const Eigen::Map<const nn::Mat<float>> xs(cols.data(), dim, n);
  std::mt19937_64 rng(1);
  PerObjectTd3Agent& agent = learner.td3_agent();
  const ActionChoice greedy = agent.act(cols.data(), n, Exploration{}, rng);
  std::printf("scene %d: the agent slides object %d\n", index, greedy.object);
  const std::vector<int> offsets = {0, n};
  std::vector<int> all(n);
  for (int j = 0; j < n; ++j) all[j] = j;
  nn::Mat<float> none(0, n);
  const nn::Mat<float> a = agent.actor().forward(xs, offsets, all, none).array().tanh().matrix();
  for (int j = 0; j < n; ++j) {
    ActionChoice c;
    c.object = j;
    c.a_d = a(0, j);
    c.a_theta = a(1, j);
    const SlideAction s = agent.to_slide(c);
    std::printf("  object %d %s proposal d=%.3f theta=%+.2f  Q1 %7.2f\n", j,
                scene.objects[j].target ? "T" : " ", s.distance, s.angle, greedy.q[j]);
  }
  ScriptedExpert expert;
  expert.begin_episode(env, 1);
  const SlideAction e = expert.act(env);
  std::printf("  expert:  object %d d=%.3f theta=%+.2f  Q1 %7.2f\n", e.object, e.distance,
              e.angle, q1_of(agent, xs, e));
}

int run(const Options& o) {
  const AppConfig app = load_app_config(o.config.empty() ? default_app_config_path() : o.config);
  const TrainSettings s =
      load_checkpoint_train_settings(o.checkpoint, o.train_config, "q_probe");
  PerObjectTd3Learner learner(s.agent_config().td3, s.observation, app.sim.workspace, app.task,
                      app.sim.primitive);
  learner.load(std::filesystem::path(o.checkpoint) / "agent");
  const Suite suite = load_suite_file(o.suite);
  SlideEnv env({app.sim, app.task, app.reward});
  for (int i = o.first; i < o.first + o.count && i < static_cast<int>(suite.scenes.size()); ++i) {
    probe(learner, env, suite.scenes[i], i);
  }
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("q_probe", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
