#include "flatslide/act_lookahead.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "flatslide/act_veto.h"
#include "flatslide/expert.h"
#include "td3_math.h"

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
  LookaheadTally& tally;
};

// The `lookahead` objects of `choice` of highest Q1, each with its own
// proposal, best first.
std::vector<ActionChoice> candidates_of(const ActionChoice& choice, int lookahead) {
  std::vector<int> order = by_q(choice);
  order.resize(std::min(order.size(), static_cast<size_t>(lookahead)));
  std::vector<ActionChoice> out;
  for (int k : order) out.push_back(candidate_of(choice, k));
  return out;
}

struct Best {
  int index = -1;  // into the candidates searched
  double score = -std::numeric_limits<double>::infinity();
};

Best best_of(Search& s, const SimState& at, const std::vector<ActionChoice>& candidates, int depth,
             int budget);

// What the greedy (vetoed) steps from the twin's state say of it, with
// `left` steps of the episode left (0: the step limit ends it). By value:
// the discounted return of lookahead_rollout steps plus the discounted V
// of where they end (no V once no step is left; 0 rollout steps: V alone).
// In actions (lookahead_actions): the least j + h(s_j) over those steps
// (j = 0: the state itself); a fall or an unstable step ends the prefix,
// a success at step j is worth j. Each is computed only where read.
// In actions, the rollout is cut (`cut`, the rest unread) once 1 + the
// fewest actions it can still reach would score under `cut_below`: steps
// from j on cost at least j (h is never negative).
struct Rollout {
  double value = 0;
  double actions = 0;
  bool cut = false;
};

Rollout roll_out(Search& s, int left, double cut_below) {
  const PerObjectTd3Config& c = s.agent.config();
  const bool value = !c.lookahead_actions || c.lookahead_actions_slack > 0;
  bool counting = c.lookahead_actions;  // the action estimate's prefix is open
  Rollout out;
  if (counting) out.actions = expert_cost_to_go(s.twin);
  const int steps = std::min(c.lookahead_rollout, left);
  double scale = 1;
  for (int j = 1; j <= steps; ++j) {
    const double reachable = counting ? std::min(out.actions, double(j)) : out.actions;
    if (c.lookahead_actions && -1.0 - reachable < cut_below) {
      out.cut = true;
      ++s.tally.cut;
      return out;
    }
    if (!value && !(counting && out.actions > j)) return out;  // later steps cost at least j
    const ActionChoice a = greedy_choice(s.agent, s.obs, s.twin, s.columns);
    if (a.object < 0) return out;
    const StepResult r = s.twin.step(s.agent.to_slide(a));
    ++s.tally.slides;
    out.value += scale * r.reward.total;
    scale *= c.lookahead_discount;
    if (counting && (r.status.any_fell || r.primitive.unstable)) {
      counting = false;
    } else if (counting && r.end == EpisodeEnd::kSuccess) {
      out.actions = std::min(out.actions, double(j));
      counting = false;
    } else if (counting) {
      out.actions = std::min(out.actions, j + expert_cost_to_go(s.twin));
    }
    if (r.done()) return out;
  }
  if (value && steps < left) out.value += scale * state_value(s.agent, s.obs, s.twin, s.columns);
  return out;
}

struct Outcome {
  bool acceptable = false;  // dropped nothing, stable, executed, moved its object
  bool success = false;
  // By value: r + discount * (search below or the rollout's value); in
  // actions: minus the estimated actions, 1 for this slide included.
  double score = 0;
  double value = 0;  // in actions with a slack: the by-value score
};

constexpr double kNoCut = -std::numeric_limits<double>::infinity();

// Slides `candidate` from `start` in the twin, with `budget` steps of the
// episode left counting this one; by value, scores the result by
// `depth - 1` more levels of search (the rollout's value at the last level);
// in actions, by 1 + the rollout's estimate, or -inf once its rollout shows
// it would score under `cut_below` (Rollout).
Outcome try_slide(Search& s, const SimState& start, const ActionChoice& candidate, int depth,
                  int budget, double cut_below = kNoCut) {
  s.twin.reset(start);
  const ObjectState before = s.twin.states().at(candidate.object);
  const StepResult r = s.twin.step(s.agent.to_slide(candidate));
  ++s.tally.slides;
  const ObjectState& after = r.states.at(candidate.object);
  Outcome o;
  o.success = r.end == EpisodeEnd::kSuccess;
  o.acceptable = r.primitive.executed && !r.primitive.unstable && !r.status.any_fell &&
                 std::hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y) >=
                     kMovedNothingM;
  const PerObjectTd3Config& c = s.agent.config();
  if (c.lookahead_actions) {
    const bool lost = r.status.any_fell || r.primitive.unstable || !r.primitive.executed;
    o.score = lost ? -std::numeric_limits<double>::infinity() : -1.0;
    o.value = r.reward.total;
    if (lost || o.success) return o;
    const Rollout after = roll_out(s, r.done() ? 0 : budget - 1, cut_below);  // an end without success: h alone
    if (after.cut) {
      o.score = -std::numeric_limits<double>::infinity();
      return o;
    }
    o.score -= after.actions;
    o.value += c.lookahead_discount * after.value;
    return o;
  }
  if (!c.lookahead_value) return o;
  o.score = r.reward.total;
  const int left = budget - 1;
  if (r.done() || left <= 0) return o;
  double below = 0;
  if (depth <= 1) {
    below = roll_out(s, left, kNoCut).value;
  } else {
    const SimState next = s.twin.save();
    const ActionChoice inner = greedy_choice(s.agent, s.obs, s.twin, s.columns);
    const Best b = inner.object >= 0
                       ? best_of(s, next, candidates_of(inner, c.lookahead), depth - 1, left)
                       : Best{};
    below = b.index >= 0 ? b.score : 0.0;
  }
  o.score += c.lookahead_discount * below;
  return o;
}

// Of the outcomes within `slack` estimated actions of the fewest
// (`fewest`), the one of highest by-value score (ties: the first tried).
Best by_value_within(const std::vector<Outcome>& tried, const Best& fewest, double slack) {
  Best out = fewest;
  double value = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < tried.size(); ++i) {
    const Outcome& o = tried[i];
    if (std::isfinite(o.score) && o.score >= fewest.score - slack && o.value > value) {
      out = Best{static_cast<int>(i), o.score};
      value = o.value;
    }
  }
  return out;
}

// The pick among outcomes scored by value or in actions: a success at once
// (the first), else the highest score (ties: the first tried), within the
// actions' slack by value.
Best pick(const std::vector<Outcome>& tried, const PerObjectTd3Config& c) {
  Best best;
  for (size_t i = 0; i < tried.size(); ++i) {
    const int index = static_cast<int>(i);
    if (tried[i].success) return Best{index, tried[i].score};
    if (tried[i].score > best.score) best = Best{index, tried[i].score};
  }
  const bool slack = c.lookahead_actions && c.lookahead_actions_slack > 0;
  return slack ? by_value_within(tried, best, c.lookahead_actions_slack) : best;
}

// In actions with lookahead_cut: the score under which an outcome changes
// no pick of `tried` and the outcomes to come (scores only rise): under the
// `ranks`-th best score so far and more than the slack under the best, so
// it is neither the fewest, nor within the slack, nor among the `ranks`
// best (the bases to_refine takes); kNoCut until `ranks` scores are known.
double cut_below(const std::vector<Outcome>& tried, int ranks, const PerObjectTd3Config& c) {
  if (!c.lookahead_actions || !c.lookahead_cut) return kNoCut;
  std::vector<double> scores;
  for (const Outcome& o : tried) {
    if (std::isfinite(o.score)) scores.push_back(o.score);
  }
  if (scores.size() < static_cast<size_t>(ranks)) return kNoCut;
  std::sort(scores.begin(), scores.end(), std::greater<double>());
  const double slack = c.lookahead_actions_slack > 0 ? c.lookahead_actions_slack : 0.0;
  return std::min(scores.front() - slack, scores[static_cast<size_t>(ranks) - 1]);
}

// Appends the outcome of each of `candidates` slid from `at` to `tried`,
// stopping after a simulated success; in actions, an outcome that cannot
// change the pick nor be among the `ranks` best is cut short (cut_below).
void try_each(Search& s, const SimState& at, const std::vector<ActionChoice>& candidates, int depth,
              int budget, std::vector<Outcome>& tried, int ranks = 1) {
  const PerObjectTd3Config& c = s.agent.config();
  for (const ActionChoice& candidate : candidates) {
    tried.push_back(try_slide(s, at, candidate, depth, budget, cut_below(tried, ranks, c)));
    if (tried.back().success) return;
  }
}

// The best of `candidates`, each slid from `at`; a simulated success ends
// the search at once.
Best best_of(Search& s, const SimState& at, const std::vector<ActionChoice>& candidates, int depth,
             int budget) {
  const PerObjectTd3Config& c = s.agent.config();
  if (c.lookahead_value || c.lookahead_actions) {
    std::vector<Outcome> tried;
    try_each(s, at, candidates, depth, budget, tried);
    return pick(tried, c);
  }
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Outcome o = try_slide(s, at, candidates[i], depth, budget);
    if (o.success || o.acceptable) return Best{static_cast<int>(i), o.success ? o.score : 0.0};
  }
  return Best{};
}

// PerObjectTd3Config::lookahead_refine_d: `base` with its action moved by
// every pair of offsets but (0, 0), a_d clamped to [-1, 1], a_theta wrapped.
std::vector<ActionChoice> refinements_of(const ActionChoice& base, const PerObjectTd3Config& c) {
  std::vector<ActionChoice> out;
  for (float d : td3::with_signs(c.lookahead_refine_d)) {
    for (float t : td3::with_signs(c.lookahead_refine_theta)) {
      if (d == 0.f && t == 0.f) continue;
      ActionChoice v = base;
      v.a_d = std::clamp(base.a_d + d, -1.f, 1.f);
      v.a_theta = td3::wrap_unit(base.a_theta + t);
      out.push_back(v);
    }
  }
  return out;
}

bool same_slide(const ActionChoice& a, const ActionChoice& b) {
  constexpr float kSameUnits = 1e-5f;  // action units: float sums of the offsets
  return a.object == b.object && std::abs(a.a_d - b.a_d) < kSameUnits &&
         std::abs(td3::wrap_unit(a.a_theta - b.a_theta)) < kSameUnits;
}

// refinements_of(base) less the slides already in `tried`.
std::vector<ActionChoice> untried_refinements_of(const ActionChoice& base,
                                                 const std::vector<ActionChoice>& tried,
                                                 const PerObjectTd3Config& c) {
  std::vector<ActionChoice> out;
  for (const ActionChoice& v : refinements_of(base, c)) {
    const auto same = [&v](const ActionChoice& t) { return same_slide(v, t); };
    if (std::none_of(tried.begin(), tried.end(), same)) out.push_back(v);
  }
  return out;
}

// The chosen one and, with lookahead_refine_top n, the next n - 1 of
// fewest estimated actions (no slide that drops something), best first.
std::vector<size_t> to_refine(const std::vector<Outcome>& tried, const Best& chosen,
                              const PerObjectTd3Config& c) {
  std::vector<size_t> order;
  for (size_t i = 0; i < tried.size(); ++i) {
    if (i != size_t(chosen.index) && std::isfinite(tried[i].score)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&tried](size_t a, size_t b) { return tried[a].score > tried[b].score; });
  order.resize(std::min(order.size(), size_t(std::max(c.lookahead_refine_top - 1, 0))));
  order.insert(order.begin(), size_t(chosen.index));
  return order;
}

// The look-ahead in estimated actions with the chosen candidate refined
// (lookahead_refine_d): the candidates, then the refinements of the chosen
// one (and the next lookahead_refine_top - 1) unless a candidate already
// succeeded, all picked from together; while a refinement wins, its own
// untried refinements join, for at most lookahead_refine_rounds rounds.
// `candidates` gains the refinements tried.
Best refined_best_of(Search& s, const SimState& at, std::vector<ActionChoice>& candidates,
                     int budget) {
  const PerObjectTd3Config& c = s.agent.config();
  std::vector<Outcome> tried;
  try_each(s, at, candidates, 1, budget, tried, std::max(c.lookahead_refine_top, 1));
  Best best = pick(tried, c);
  for (int round = 0; round < c.lookahead_refine_rounds; ++round) {
    if (best.index < 0 || tried.back().success) break;
    const size_t first = candidates.size();  // this round's first slide
    const std::vector<size_t> bases =
        round == 0 ? to_refine(tried, best, c) : std::vector<size_t>{size_t(best.index)};
    for (size_t b : bases) {
      const std::vector<ActionChoice> around = untried_refinements_of(candidates[b], candidates, c);
      candidates.insert(candidates.end(), around.begin(), around.end());
    }
    if (candidates.size() == first) break;
    const std::vector<ActionChoice> more(candidates.begin() + std::ptrdiff_t(first),
                                         candidates.end());
    try_each(s, at, more, 1, budget, tried);
    best = pick(tried, c);
    if (static_cast<size_t>(best.index) < first) break;  // no refinement won
  }
  return best;
}

// The scripted expert's act at `env`'s state as one more candidate (its
// object's Q1 and proposals kept; the action encoded in the agent's units).
ActionChoice expert_candidate(const PerObjectTd3Agent& agent, const SlideEnv& env, const ActionChoice& chosen) {
  ScriptedExpert expert;
  expert.begin_episode(env, 0);
  const SlideAction a = expert.act(env);
  ActionChoice c = chosen;
  c.object = a.object;
  agent.encode(a.distance, a.angle, c.a_d, c.a_theta);
  return c;
}

void look_ahead(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                ActionChoice& choice, std::vector<float>& columns, LookaheadTally& tally) {
  SlideEnv twin(env.config());
  Search s{agent, obs, twin, columns, tally};
  const PerObjectTd3Config& c = agent.config();
  const int depth = c.lookahead_value && !c.lookahead_actions ? c.lookahead_depth : 1;
  const int budget = env.config().task.max_steps - env.steps();
  std::vector<ActionChoice> candidates = candidates_of(choice, c.lookahead);
  if (c.lookahead_expert) candidates.push_back(expert_candidate(agent, env, choice));
  const bool refine = c.lookahead_actions &&
                      !(c.lookahead_refine_d.empty() && c.lookahead_refine_theta.empty());
  const Best best = refine ? refined_best_of(s, env.save(), candidates, budget)
                           : best_of(s, env.save(), candidates, depth, budget);
  if (best.index >= 0) choice = candidates[static_cast<size_t>(best.index)];
}

}  // namespace

ActionChoice choose_action(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                           const Exploration& explore, std::mt19937_64& rng,
                           std::vector<float>& columns, LookaheadTally* tally) {
  const int n = static_cast<int>(env.states().size());
  columns.resize(static_cast<size_t>(n) * obs.object_dim());
  obs.build(env.scene(), env.states(), columns.data());
  ActionChoice c = agent.act(columns.data(), n, explore, rng, make_act_veto(env, agent));
  const bool greedy = explore.epsilon <= 0 && explore.delta <= 0;
  if (greedy && agent.config().lookahead > 0 && c.object >= 0) {
    LookaheadTally unread;
    look_ahead(agent, obs, env, c, columns, tally ? *tally : unread);
  }
  return c;
}

}  // namespace flatslide
