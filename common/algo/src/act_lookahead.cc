#include "flatslide/act_lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "flatslide/act_veto.h"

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

// max_k Q1(s, o^k, pi(s, o^k)) over the slidable objects of `env`'s state.
double state_value(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                   std::vector<float>& columns) {
  const int n = static_cast<int>(env.states().size());
  columns.resize(static_cast<size_t>(n) * obs.object_dim());
  obs.build(env.scene(), env.states(), columns.data());
  std::mt19937_64 unused(0);  // greedy: act draws nothing
  const ActionChoice c = agent.act(columns.data(), n, Exploration{}, unused);
  double best = -std::numeric_limits<double>::infinity();
  for (float q : c.q) {
    if (!std::isnan(q)) best = std::max(best, double(q));
  }
  return std::isfinite(best) ? best : 0.0;
}

struct Outcome {
  bool acceptable = false;  // dropped nothing, stable, executed, moved its object
  bool success = false;
  double score = 0;         // r + discount * V(s'), lookahead_value only
};

Outcome try_slide(PerObjectTd3Agent& agent, ObservationBuilder& obs, SlideEnv& twin,
                  const SimState& start, const ActionChoice& candidate,
                  std::vector<float>& columns) {
  twin.reset(start);
  const ObjectState before = twin.states().at(candidate.object);
  const StepResult r = twin.step(agent.to_slide(candidate));
  const ObjectState& after = r.states.at(candidate.object);
  Outcome o;
  o.success = r.end == EpisodeEnd::kSuccess;
  o.acceptable = r.primitive.executed && !r.primitive.unstable && !r.status.any_fell &&
                 std::hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y) >=
                     kMovedNothingM;
  const PerObjectTd3Config& c = agent.config();
  if (c.lookahead_value) {
    o.score = r.reward.total;
    if (!r.done()) o.score += c.lookahead_discount * state_value(agent, obs, twin, columns);
  }
  return o;
}

ActionChoice candidate_of(const ActionChoice& chosen, int k) {
  ActionChoice c = chosen;
  c.object = k;
  c.a_d = chosen.proposals.at(2 * static_cast<size_t>(k));
  c.a_theta = chosen.proposals.at(2 * static_cast<size_t>(k) + 1);
  return c;
}

void look_ahead(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                ActionChoice& choice, std::vector<float>& columns) {
  std::vector<int> order = by_q(choice);
  if (order.empty()) return;
  order.resize(std::min(order.size(), static_cast<size_t>(agent.config().lookahead)));
  const SimState start = env.save();
  SlideEnv twin(env.config());
  const bool by_value = agent.config().lookahead_value;
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int k : order) {
    const ActionChoice candidate = candidate_of(choice, k);
    const Outcome o = try_slide(agent, obs, twin, start, candidate, columns);
    if (o.success) { best = k; break; }
    if (!by_value && o.acceptable) { best = k; break; }
    if (by_value && o.score > best_score) { best = k; best_score = o.score; }
  }
  if (best >= 0) choice = candidate_of(choice, best);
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
