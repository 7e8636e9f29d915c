#include "flatslide/act_lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "flatslide/act_veto.h"
#include "flatslide/expert.h"

namespace flatslide {
namespace {

// m: a slid object that moved less than this did nothing (the pad slipped
// over it or a guard stopped it before it started).
constexpr double kMovedNothingM = 0.001;

// Objects with a Q value (slidable, not vetoed), best first (ties: lower index).
std::vector<int> by_q(const ActionChoice& c) {
  std::vector<int> order;
  for (size_t j = 0; j < c.q.size(); ++j) {
    if (!std::isnan(c.q[j])) order.push_back(static_cast<int>(j));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c.q[a] > c.q[b]; });
  return order;
}

// The agent's greedy choice for `env`'s state under `veto` (none: every
// slidable object): Q1 and pi of every object.
ActionChoice greedy_act(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                        std::vector<float>& columns, const ActVeto& veto = {}) {
  const int n = static_cast<int>(env.states().size());
  columns.resize(static_cast<size_t>(n) * obs.object_dim());
  obs.build(env.scene(), env.states(), columns.data());
  std::mt19937_64 unused(0);  // greedy: act draws nothing
  return agent.act(columns.data(), n, Exploration{}, unused, veto);
}

// The greedy choice as acting makes it, vetoes applied.
ActionChoice greedy_choice(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                           std::vector<float>& columns) {
  return greedy_act(agent, obs, env, columns, make_act_veto(env, agent));
}

// max_k Q1(s, o^k, pi(s, o^k)) over the slidable objects of `env`'s state.
double state_value(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                   std::vector<float>& columns) {
  const ActionChoice c = greedy_act(agent, obs, env, columns);
  double best = -std::numeric_limits<double>::infinity();
  for (float q : c.q) {
    if (!std::isnan(q)) best = std::max(best, double(q));
  }
  return std::isfinite(best) ? best : 0.0;
}

ActionChoice candidate_of(const ActionChoice& chosen, int k) {
  ActionChoice c = chosen;
  c.object = k;
  c.a_d = chosen.proposals.at(2 * static_cast<size_t>(k));
  c.a_theta = chosen.proposals.at(2 * static_cast<size_t>(k) + 1);
  return c;
}

// What one search needs: the agent, the observation scratch, the twin.
struct Search {
  PerObjectTd3Agent& agent;
  ObservationBuilder& obs;
  SlideEnv& twin;
  std::vector<float>& columns;
};

struct Best {
  int object = -1;
  double score = -std::numeric_limits<double>::infinity();
};

Best best_of(Search& s, const SimState& at, const ActionChoice& choice, int depth, int budget);

// The value of the twin's state with `left` steps of the episode left:
// 0 when none is left (the step limit ends it); else V(s), or with
// lookahead_rollout > 0 the discounted return of that many greedy (vetoed)
// steps in the twin plus the discounted V of where they end.
double leaf_value(Search& s, int left) {
  const PerObjectTd3Config& c = s.agent.config();
  const int steps = std::min(c.lookahead_rollout, left);
  double total = 0, scale = 1;
  for (int i = 0; i < steps; ++i) {
    const ActionChoice a = greedy_choice(s.agent, s.obs, s.twin, s.columns);
    if (a.object < 0) return total;
    const StepResult r = s.twin.step(s.agent.to_slide(a));
    total += scale * r.reward.total;
    scale *= c.lookahead_discount;
    if (r.done()) return total;
  }
  if (steps == left) return total;
  return total + scale * state_value(s.agent, s.obs, s.twin, s.columns);
}

// lookahead_actions: estimated actions from the twin's state with `left`
// steps of the episode left, the least j + h(s_j) over the first
// lookahead_rollout greedy steps (j = 0: the state itself); a fall or an
// unstable step ends the prefix, a success at step j is worth j.
double actions_to_go(Search& s, int left) {
  double best = expert_cost_to_go(s.twin);
  const int steps = std::min(s.agent.config().lookahead_rollout, left);
  for (int j = 1; j <= steps && best > j; ++j) {  // later steps cost at least j
    const ActionChoice a = greedy_choice(s.agent, s.obs, s.twin, s.columns);
    if (a.object < 0) break;
    const StepResult r = s.twin.step(s.agent.to_slide(a));
    if (r.status.any_fell || r.primitive.unstable) break;
    if (r.end == EpisodeEnd::kSuccess) return std::min(best, double(j));
    best = std::min(best, j + expert_cost_to_go(s.twin));
    if (r.done()) break;
  }
  return best;
}

struct Outcome {
  bool acceptable = false;  // dropped nothing, stable, executed, moved its object
  bool success = false;
  double score = 0;         // r + discount * (search below or leaf), lookahead_value only
};

// Slides `candidate` from `start` in the twin, with `budget` steps of the
// episode left counting this one; by value, scores the result by
// `depth - 1` more levels of search (leaf_value at the last level).
Outcome try_slide(Search& s, const SimState& start, const ActionChoice& candidate, int depth,
                  int budget) {
  s.twin.reset(start);
  const ObjectState before = s.twin.states().at(candidate.object);
  const StepResult r = s.twin.step(s.agent.to_slide(candidate));
  const ObjectState& after = r.states.at(candidate.object);
  Outcome o;
  o.success = r.end == EpisodeEnd::kSuccess;
  o.acceptable = r.primitive.executed && !r.primitive.unstable && !r.status.any_fell &&
                 std::hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y) >=
                     kMovedNothingM;
  const PerObjectTd3Config& c = s.agent.config();
  if (c.lookahead_actions) {
    const bool lost = r.status.any_fell || r.primitive.unstable || !r.primitive.executed;
    const int left = r.done() ? 0 : budget - 1;  // an end without success: h alone
    o.score = lost        ? -std::numeric_limits<double>::infinity()
              : o.success ? -1.0
                          : -(1.0 + actions_to_go(s, left));
    return o;
  }
  if (!c.lookahead_value) return o;
  o.score = r.reward.total;
  const int left = budget - 1;
  if (r.done() || left <= 0) return o;
  double below = 0;
  if (depth <= 1) {
    below = leaf_value(s, left);
  } else {
    const SimState next = s.twin.save();
    const ActionChoice inner = greedy_choice(s.agent, s.obs, s.twin, s.columns);
    const Best b = inner.object >= 0 ? best_of(s, next, inner, depth - 1, left) : Best{};
    below = b.object >= 0 ? b.score : 0.0;
  }
  o.score += c.lookahead_discount * below;
  return o;
}

// The best of `choice`'s `lookahead` objects of highest Q1, each slid from
// `at`; a simulated success ends the search at once.
Best best_of(Search& s, const SimState& at, const ActionChoice& choice, int depth, int budget) {
  std::vector<int> order = by_q(choice);
  order.resize(std::min(order.size(), static_cast<size_t>(s.agent.config().lookahead)));
  const bool by_value = s.agent.config().lookahead_value || s.agent.config().lookahead_actions;
  Best best;
  for (int k : order) {
    const Outcome o = try_slide(s, at, candidate_of(choice, k), depth, budget);
    if (o.success) return Best{k, o.score};
    if (!by_value && o.acceptable) return Best{k, 0.0};
    if (by_value && o.score > best.score) best = Best{k, o.score};
  }
  return best;
}

void look_ahead(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                ActionChoice& choice, std::vector<float>& columns) {
  SlideEnv twin(env.config());
  Search s{agent, obs, twin, columns};
  const PerObjectTd3Config& c = agent.config();
  const int depth = c.lookahead_value && !c.lookahead_actions ? c.lookahead_depth : 1;
  const int budget = env.config().task.max_steps - env.steps();
  const Best best = best_of(s, env.save(), choice, depth, budget);
  if (best.object >= 0) choice = candidate_of(choice, best.object);
}

}  // namespace

ActionChoice choose_action(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                           const Exploration& explore, std::mt19937_64& rng,
                           std::vector<float>& columns) {
  const int n = static_cast<int>(env.states().size());
  columns.resize(static_cast<size_t>(n) * obs.object_dim());
  obs.build(env.scene(), env.states(), columns.data());
  ActionChoice c = agent.act(columns.data(), n, explore, rng, make_act_veto(env, agent));
  const bool greedy = explore.epsilon <= 0 && explore.delta <= 0;
  if (greedy && agent.config().lookahead > 0 && c.object >= 0) {
    look_ahead(agent, obs, env, c, columns);
  }
  return c;
}

}  // namespace flatslide
