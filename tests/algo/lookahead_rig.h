// What the look-ahead tests share: an untrained agent on random six-object
// scenes (table guard off, so its proposals often drop objects), its greedy
// act, each object's proposal slid in a fresh env, and the brute-force count
// of estimated actions the look-ahead's choice is checked against.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "flatslide/act_lookahead.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/scenegen.h"

namespace flatslide::testing {

struct Rig {
  AppConfig app;
  EnvConfig env_config;
  ObservationBuilder obs{ObservationConfig{}, app.sim.workspace, app.task};
  Rig() {
    app.sim.primitive.keep_on_table = false;
    env_config = {app.sim, app.task, app.reward};
  }
  PerObjectTd3Config config(int lookahead, bool by_value, int depth = 1, int rollout = 0,
                            bool actions = false) const {
    PerObjectTd3Config c;
    c.actor = {{32, 32}, {32}, false};
    c.critic = {{32, 32}, {32}, false};
    c.lookahead = lookahead;
    c.lookahead_value = by_value;
    c.lookahead_depth = depth;
    c.lookahead_rollout = rollout;
    c.lookahead_actions = actions;
    c.lookahead_actions_slack = 0;  // the fewest actions alone
    c.lookahead_expert = false;     // the agent's own candidates alone
    c.lookahead_refine_d.clear();   // ... as the agent proposes them
    c.lookahead_refine_theta.clear();
    c.lookahead_refine_rounds = 1;  // with refinements: the chosen slide's, once
    c.lookahead_refine_top = 1;
    c.seed = 5;
    return c;
  }
  PerObjectTd3Agent agent(const PerObjectTd3Config& c) const {
    return PerObjectTd3Agent(obs.object_dim(), c, app.sim.primitive);
  }
  PerObjectTd3Agent agent(int lookahead, bool by_value, int depth = 1, int rollout = 0,
                          bool actions = false) const {
    return agent(config(lookahead, by_value, depth, rollout, actions));
  }
  Scene scene(uint64_t seed) const {
    return random_scene(app.table, app.sim.workspace, app.scenes, 6, 2, seed);
  }
};

inline ActionChoice choose(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                           Exploration explore = {}, uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  std::vector<float> columns;
  return choose_action(agent, obs, env, explore, rng, columns);
}

// `c` with object k's own proposal as the slide.
inline ActionChoice candidate_for(const ActionChoice& c, int k) {
  ActionChoice one = c;
  one.object = k;
  one.a_d = c.proposals[2 * k];
  one.a_theta = c.proposals[2 * k + 1];
  return one;
}

// Object k's proposal of `c` slid once from env's state in a fresh env.
inline StepResult slide_of(const SlideEnv& env, const PerObjectTd3Agent& agent,
                           const ActionChoice& c, int k, SlideEnv& fresh) {
  fresh.reset(env.save());
  return fresh.step(agent.to_slide(candidate_for(c, k)));
}

// Objects with a Q value, best first.
inline std::vector<int> q_order(const ActionChoice& c) {
  std::vector<int> order;
  for (size_t j = 0; j < c.q.size(); ++j) {
    if (!std::isnan(c.q[j])) order.push_back(static_cast<int>(j));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c.q[a] > c.q[b]; });
  return order;
}

// The `n` objects of highest Q value, best first.
inline std::vector<int> q_best(const ActionChoice& c, size_t n) {
  std::vector<int> order = q_order(c);
  if (order.size() > n) order.resize(n);
  return order;
}

// lookahead_actions with rollout 3: each candidate scored by 1 + the least
// j + h(s_j) over the greedy steps after it (a fall ends them; a success at
// step j is j), h the expert's cost-to-go; a slide that drops something
// never wins; the fewest estimated actions win.
inline double brute_actions(PerObjectTd3Agent& plain, ObservationBuilder& obs, SlideEnv& fresh,
                            const StepResult& first, int rollout) {
  if (first.status.any_fell || first.primitive.unstable || !first.primitive.executed) {
    return std::numeric_limits<double>::infinity();
  }
  if (first.end == EpisodeEnd::kSuccess) return 1;
  double best = expert_cost_to_go(fresh);
  for (int j = 1; j <= rollout && !first.done(); ++j) {
    const ActionChoice a = choose(plain, obs, fresh);
    if (a.object < 0) break;
    const StepResult r = fresh.step(plain.to_slide(a));
    if (r.status.any_fell || r.primitive.unstable) break;
    if (r.end == EpisodeEnd::kSuccess) { best = std::min(best, double(j)); break; }
    best = std::min(best, j + expert_cost_to_go(fresh));
    if (r.done()) break;
  }
  return 1 + best;
}

// Of `candidates`, each slid in a fresh copy of `env`: the first that
// succeeds, else the fewest brute_actions (the first of those tied), with
// its estimate (infinite: every one dropped something).
struct Fewest {
  ActionChoice choice;
  double actions = std::numeric_limits<double>::infinity();
  bool success = false;
};
inline Fewest fewest_of(PerObjectTd3Agent& plain, ObservationBuilder& obs, const SlideEnv& env,
                        const std::vector<ActionChoice>& candidates) {
  Fewest out{candidates.front()};
  for (const ActionChoice& candidate : candidates) {
    SlideEnv fresh(env.config());
    fresh.reset(env.save());
    const StepResult r = fresh.step(plain.to_slide(candidate));
    const double actions = brute_actions(plain, obs, fresh, r, 3);
    if (r.end == EpisodeEnd::kSuccess) return Fewest{candidate, actions, true};
    if (actions < out.actions) out = Fewest{candidate, actions};
  }
  return out;
}

}  // namespace flatslide::testing
