// Learner speed of the paper's method with the default configuration, one
// thread: updates per second (minibatch sampled from replay, observations
// rendered, one TD3 update), samples per second, and the time to choose an
// action among 9 objects (observation + policy + Q over all objects).
// --algo NAME measures a baseline (agent.h) instead: the same figures, with
// observations counted inside its update (each agent builds its own batch).
//
// Usage: learner_bench --help
#include <algorithm>
#include <cstdio>
#include <string>

#include "cpu_time.h"
#include "flatslide/agent.h"
#include "flatslide/agent_policy.h"
#include "flatslide/app_config.h"
#include "flatslide/batch_builder.h"
#include "flatslide/cli.h"
#include "flatslide/random_policy.h"
#include "flatslide/recorder.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/rollout.h"
#include "flatslide/scenegen.h"
#include "flatslide/slide_plan.h"
#include "flatslide/trainer.h"

namespace flatslide {
namespace {

// Random-policy transitions from scenes of 3, 6 and 9 objects.
void fill(ReplayBuffer& buffer, const AppConfig& app, int episodes) {
  SlideEnv env({app.sim, app.task, app.reward});
  RandomPolicy random(app.seed);
  EpisodeRecorder recorder(/*n_step=*/1, /*gamma=*/0.95);
  for (int e = 0; e < episodes; ++e) {
    const int n = 3 * (1 + e % 3);
    const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, n, n / 3,
                                     derive_seed(app.seed, e));
    env.reset(scene);
    recorder.begin(env, {static_cast<uint64_t>(e), 0, false});
    random.begin_episode(env, e);
    while (!env.done()) {
      const SlideAction a = random.act(env);
      recorder.observe(a, env.step(a));
    }
    for (Transition& t : recorder.transitions()) buffer.insert(std::move(t));
    recorder.clear_output();
  }
}

// us per plan_drag (slide_plan.h) of one object of env's 9-object scene, at
// proposals spread over d and theta: what predicting a drag's guard costs.
double plan_drag_us(const SlideEnv& env, const AppConfig& app) {
  const int n = static_cast<int>(env.states().size());
  const int rounds = 200;
  double sink = 0;
  const double t0 = cpu_seconds();
  for (int r = 0; r < rounds; ++r) {
    for (int k = 0; k < n; ++k) {
      const Pose2& p = env.states()[k].pose;
      const double angle = -3.1 + 6.2 * ((r * n + k) % 37) / 36.0;
      sink += plan_drag(env.scene(), env.states(), app.sim.workspace, app.sim.primitive, k,
                        {p.x, p.y}, 0.01 + 0.14 * (r % 5) / 4.0, angle).distance;
    }
  }
  const double us = 1e6 * (cpu_seconds() - t0) / (rounds * n);
  return sink >= 0 ? us : -us;  // keeps the loop from being optimised away
}

// ms per greedy action of an untrained agent acting with `config`'s
// look-ahead (act_lookahead.h) on env's 9-object scene: what the look-ahead
// adds to the evaluator's and the bridge's steps (twin builds, slides,
// policy passes).
double lookahead_act_ms(const SlideEnv& env, ObservationBuilder& obs,
                        const PerObjectTd3Config& config, const AppConfig& app) {
  PerObjectTd3Agent agent(obs.object_dim(), config, app.sim.primitive);
  AgentPolicy policy(agent, obs);
  const int acts = 20;
  const double t0 = cpu_seconds();
  for (int i = 0; i < acts; ++i) policy.act(env);
  return 1e3 * (cpu_seconds() - t0) / acts;
}

// `c`'s networks, acting by value over `candidates` objects searched `depth`
// slides deep, each scored after `rollout` greedy twin steps.
PerObjectTd3Config by_value(PerObjectTd3Config c, int candidates, int depth, int rollout) {
  c.lookahead = candidates;
  c.lookahead_value = true;
  c.lookahead_actions = false;
  c.lookahead_expert = false;
  c.lookahead_depth = depth;
  c.lookahead_rollout = rollout;
  return c;
}

// `c`'s networks, acting with the default look-ahead.
PerObjectTd3Config default_act(PerObjectTd3Config c) {
  const PerObjectTd3Config d;
  c.lookahead = d.lookahead;
  c.lookahead_value = d.lookahead_value;
  c.lookahead_actions = d.lookahead_actions;
  c.lookahead_actions_slack = d.lookahead_actions_slack;
  c.lookahead_expert = d.lookahead_expert;
  c.lookahead_depth = d.lookahead_depth;
  c.lookahead_rollout = d.lookahead_rollout;
  c.lookahead_refine_d = d.lookahead_refine_d;
  c.lookahead_refine_theta = d.lookahead_refine_theta;
  c.lookahead_refine_rounds = d.lookahead_refine_rounds;
  c.lookahead_refine_top = d.lookahead_refine_top;
  c.lookahead_cut = d.lookahead_cut;
  return c;
}

// A baseline through the Agent interface (observations inside update()).
int run_agent(Algorithm algo, int updates, int batch) {
  const AppConfig app = load_app_config(default_app_config_path());
  ReplayConfig rc;
  rc.samples_per_insert = 0;
  rc.min_size_to_sample = 1;
  ReplayBuffer buffer(train_buffer_options(rc));
  fill(buffer, app, 60);
  AgentConfig ac;
  ac.algorithm = algo;
  const std::unique_ptr<Agent> agent =
      make_agent(ac, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
  std::vector<Transition> sample;
  std::mt19937_64 rng(1);
  double t_sample = 0, t_update = 0;
  for (int i = 0; i < updates + 3; ++i) {  // 3 warm-up updates, not timed
    const double t0 = cpu_seconds();
    buffer.sample(batch, sample);
    const double t1 = cpu_seconds();
    agent->update(sample, rng);
    const double t2 = cpu_seconds();
    if (i < 3) continue;
    t_sample += t1 - t0;
    t_update += t2 - t1;
  }
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(random_scene(app.table, app.sim.workspace, app.scenes, 9, 3, 99));
  const int acts = 2000;
  const double a0 = cpu_seconds();
  for (int i = 0; i < acts; ++i) agent->act(env, Exploration{}, rng);
  const double infer_us = 1e6 * (cpu_seconds() - a0) / acts;
  const double per_update = (t_sample + t_update) / updates;
  std::printf("%s: batch %d, %d updates, buffer %zu transitions\n",
              std::string(algorithm_name(algo)).c_str(), batch, updates, buffer.size());
  std::printf("per update: sample %.2f ms, observations + update %.2f ms CPU\n",
              1e3 * t_sample / updates, 1e3 * t_update / updates);
  std::printf("action among 9 objects: %.1f us CPU\n", infer_us);
  std::printf("{\"algo\": \"%s\", \"updates_per_s\": %.2f, \"samples_per_s\": %.1f, "
              "\"actor_infer_us_n9\": %.1f}\n",
              std::string(algorithm_name(algo)).c_str(), 1.0 / per_update, batch / per_update,
              infer_us);
  return 0;
}

int run(int updates, int batch, bool context_max, double margin_weight, int demo_rows) {
  const AppConfig app = load_app_config(default_app_config_path());
  ReplayConfig rc;
  rc.samples_per_insert = 0;
  rc.min_size_to_sample = 1;
  ReplayBuffer buffer(train_buffer_options(rc));
  fill(buffer, app, 60);
  ObservationBuilder obs(ObservationConfig{}, app.sim.workspace, app.task);
  PerObjectTd3Config oc;
  oc.actor.context_max = oc.critic.context_max = context_max;
  oc.margin_weight = margin_weight;
  const int lookahead = 3;  // by value: the cluster evaluator's act (evaluator.rollout off)
  oc.lookahead = 0;  // the action time below is the networks'; the look-ahead's is apart
  PerObjectTd3Agent agent(obs.object_dim(), oc, app.sim.primitive);
  BatchBuilder builder(obs, agent);
  std::vector<Transition> sample;
  AgentBatch b;
  std::mt19937_64 rng(1);
  double t_sample = 0, t_build = 0, t_update = 0;
  for (int i = 0; i < updates + 3; ++i) {  // 3 warm-up updates, not timed
    const double t0 = cpu_seconds();
    buffer.sample(batch, sample);
    const double t1 = cpu_seconds();
    builder.build(sample, b);
    b.demo_rows = std::min(demo_rows, batch);  // as if the first rows came from B_d
    const double t2 = cpu_seconds();
    agent.update(b, rng);
    const double t3 = cpu_seconds();
    if (i < 3) continue;
    t_sample += t1 - t0;
    t_build += t2 - t1;
    t_update += t3 - t2;
  }
  // Action choice among 9 objects.
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(random_scene(app.table, app.sim.workspace, app.scenes, 9, 3, 99));
  AgentPolicy policy(agent, obs);
  const int acts = 2000;
  const double a0 = cpu_seconds();
  for (int i = 0; i < acts; ++i) policy.act(env);
  const double infer_us = 1e6 * (cpu_seconds() - a0) / acts;
  const double plan_us = plan_drag_us(env, app);
  const double lookahead_ms = lookahead_act_ms(env, obs, by_value(oc, lookahead, 1, 0), app);
  const double depth2_ms = lookahead_act_ms(env, obs, by_value(oc, lookahead, 2, 0), app);
  const double rollout5_ms = lookahead_act_ms(env, obs, by_value(oc, lookahead, 1, 5), app);
  PerObjectTd3Config no_refine = default_act(oc);  // the chosen slide as proposed
  no_refine.lookahead_refine_d.clear();
  no_refine.lookahead_refine_theta.clear();
  PerObjectTd3Config no_expert = no_refine;
  no_expert.lookahead_expert = false;
  PerObjectTd3Config fewest = no_expert;  // in estimated actions, the fewest alone
  fewest.lookahead_actions_slack = 0;
  const double actions9_ms = lookahead_act_ms(env, obs, fewest, app);
  const double no_expert_ms = lookahead_act_ms(env, obs, no_expert, app);
  const double default_ms = lookahead_act_ms(env, obs, default_act(oc), app);
  const double no_refine_ms = lookahead_act_ms(env, obs, no_refine, app);
  PerObjectTd3Config one_round = default_act(oc);  // the chosen slide's refinements alone
  one_round.lookahead_refine_rounds = 1;
  one_round.lookahead_refine_top = 1;
  const double one_round_ms = lookahead_act_ms(env, obs, one_round, app);
  PerObjectTd3Config uncut = default_act(oc);  // every rollout run to its end
  uncut.lookahead_cut = false;
  const double uncut_ms = lookahead_act_ms(env, obs, uncut, app);
  const double per_update = (t_sample + t_build + t_update) / updates;
  std::printf("batch %d (%d as demonstrations), %d updates, object_dim %d, context %s, "
              "margin weight %g, buffer %zu transitions\n", batch, b.demo_rows, updates,
              obs.object_dim(), context_max ? "mean+max" : "mean", margin_weight, buffer.size());
  std::printf("per update: sample %.2f ms, observations %.2f ms, TD3 update %.2f ms CPU\n",
              1e3 * t_sample / updates, 1e3 * t_build / updates, 1e3 * t_update / updates);
  std::printf("action among 9 objects: %.1f us CPU\n", infer_us);
  std::printf("drag plan (reach, table and shove guards) of one of 9 objects: %.2f us CPU\n",
              plan_us);
  std::printf("greedy action among 9 objects with the look-ahead by value (lookahead %d): %.1f ms CPU "
              "one slide per candidate, %.1f ms two slides deep, %.1f ms with the 5-step rollout; "
              "every object scored in estimated actions with the rollout (lookahead 9, "
              "lookahead_actions): %.1f ms; the default act (agent.lookahead %d): %.1f ms; without "
              "the chosen slide's refinements (lookahead_refine_d, lookahead_refine_theta empty) "
              "and without the expert's act a candidate (lookahead_expert off): %.1f ms; without "
              "the refinements alone: %.1f ms; one round of refinements of the chosen slide alone "
              "(lookahead_refine_rounds 1, lookahead_refine_top 1): %.1f ms; the default act without "
              "the cut (lookahead_cut off, the same choice): %.1f ms\n",
              lookahead, lookahead_ms, depth2_ms, rollout5_ms, actions9_ms,
              PerObjectTd3Config{}.lookahead, default_ms, no_expert_ms, no_refine_ms, one_round_ms,
              uncut_ms);
  std::printf("{\"updates_per_s\": %.2f, \"samples_per_s\": %.1f, \"actor_infer_us_n9\": %.1f, "
              "\"plan_drag_us_n9\": %.2f, \"act_lookahead_ms_n9\": %.1f, "
              "\"act_lookahead_depth2_ms_n9\": %.1f, \"act_lookahead_rollout5_ms_n9\": %.1f, "
              "\"act_lookahead_actions9_ms_n9\": %.1f, \"act_default_ms_n9\": %.1f, \"act_no_expert_ms_n9\": %.1f, "
              "\"act_no_refine_ms_n9\": %.1f, \"act_one_round_ms_n9\": %.1f, \"act_uncut_ms_n9\": %.1f}\n",
              1.0 / per_update, batch / per_update, infer_us, plan_us, lookahead_ms, depth2_ms,
              rollout5_ms, actions9_ms, default_ms, no_expert_ms, no_refine_ms, one_round_ms,
              uncut_ms);
  return 0;
}

struct Options {
  int updates = 30;
  int batch = TrainerConfig{}.batch_size;
  std::string algo = "ours";
  bool context_max = PerObjectTd3Config{}.actor.context_max;
  double margin_weight = PerObjectTd3Config{}.margin_weight;
  int demo_rows = -1;  // -1: the replay's default share of the batch
};

constexpr const char* kDescription =
    "Learner updates/s, samples/s and the 9-object action time of the default\n"
    "configuration, one thread (CPU time); last line is JSON.";

void declare(cli::Parser& p, Options& o) {
  p.option("--updates", o.updates, "N", "timed updates");
  p.option("--batch", o.batch, "B", "transitions per update");
  p.option("--algo", o.algo, "NAME", "the agent").one_of(cli::split_list(kAlgorithmNames));
  p.option("--context-max", o.context_max, "0|1",
           "ours with (1) or without (0) the max over the other objects");
  p.option("--margin-weight", o.margin_weight, "W", "ours: the large-margin loss's weight (0 = off)")
      .min(0);
  p.option("--demo-rows", o.demo_rows, "N",
           "ours: rows of each batch counted as demonstrations (-1: demo_fraction of the batch)")
      .min(-1);
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("learner_bench", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] {
    const Algorithm algo = *parse_algorithm(o.algo);  // --algo's choices are its names
    const int demo_rows = o.demo_rows >= 0
                              ? o.demo_rows
                              : static_cast<int>(ReplayConfig{}.demo_fraction * o.batch);
    if (algo == Algorithm::kPerObjectTd3) {
      return run(o.updates, o.batch, o.context_max, o.margin_weight, demo_rows);
    }
    return run_agent(algo, o.updates, o.batch);
  });
}
