// choose_action (flatslide/act_lookahead.h): with the look-ahead off it is
// the agent's act; with it on, the choice is checked here against slides
// simulated independently from the same state, on random scenes where an
// untrained agent's proposals often drop objects (table guard off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "flatslide/act_lookahead.h"
#include "flatslide/act_veto.h"
#include "flatslide/app_config.h"
#include "flatslide/expert.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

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

ActionChoice choose(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env,
                    Exploration explore = {}, uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  std::vector<float> columns;
  return choose_action(agent, obs, env, explore, rng, columns);
}

// Object k's proposal of `c` slid once from env's state in a fresh env.
StepResult slide_of(const SlideEnv& env, const PerObjectTd3Agent& agent, const ActionChoice& c,
                    int k, SlideEnv& fresh) {
  ActionChoice one = c;
  one.object = k;
  one.a_d = c.proposals[2 * k];
  one.a_theta = c.proposals[2 * k + 1];
  fresh.reset(env.save());
  return fresh.step(agent.to_slide(one));
}

bool acceptable(const SlideEnv& env, const StepResult& r, int k) {
  const Pose2& a = env.states()[k].pose;
  const Pose2& b = r.states[k].pose;
  return r.end == EpisodeEnd::kSuccess ||
         (r.primitive.executed && !r.primitive.unstable && !r.status.any_fell &&
          std::hypot(b.x - a.x, b.y - a.y) >= 0.001);
}

// Objects with a Q value, best first.
std::vector<int> q_order(const ActionChoice& c) {
  std::vector<int> order;
  for (size_t j = 0; j < c.q.size(); ++j) {
    if (!std::isnan(c.q[j])) order.push_back(static_cast<int>(j));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c.q[a] > c.q[b]; });
  return order;
}

// The `n` objects of highest Q value, best first.
std::vector<int> q_best(const ActionChoice& c, size_t n) {
  std::vector<int> order = q_order(c);
  if (order.size() > n) order.resize(n);
  return order;
}

TEST(ActLookaheadTest, OffIsTheAgentsAct) {
  Rig rig;
  PerObjectTd3Agent agent = rig.agent(0, false);
  SlideEnv env(rig.env_config);
  env.reset(rig.scene(4));
  const ActionChoice c = choose(agent, rig.obs, env, {0.3, 0.2}, 11);
  std::vector<float> x(6 * rig.obs.object_dim());
  rig.obs.build(env.scene(), env.states(), x.data());
  std::mt19937_64 rng(11);
  const ActionChoice direct = agent.act(x.data(), 6, {0.3, 0.2}, rng, make_act_veto(env, agent));
  EXPECT_EQ(c.object, direct.object);
  EXPECT_EQ(c.a_d, direct.a_d);
  EXPECT_EQ(c.a_theta, direct.a_theta);
}

// The highest-Q object whose slide keeps everything on the table and moves
// it, or the plain argmax when none does.
TEST(ActLookaheadTest, VetoTakesTheBestObjectWhoseSimulatedSlideIsAcceptable) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, false);
  PerObjectTd3Agent looking = rig.agent(6, false);
  SlideEnv env(rig.env_config), fresh(rig.env_config);
  int changed = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    int expected = c0.object;
    for (int k : q_order(c0)) {
      if (acceptable(env, slide_of(env, plain, c0, k, fresh), k)) {
        expected = k;
        break;
      }
    }
    const ActionChoice c = choose(looking, rig.obs, env);
    ASSERT_EQ(c.object, expected) << "scene " << seed;
    EXPECT_EQ(c.a_d, c0.proposals[2 * expected]);
    changed += expected != c0.object ? 1 : 0;
  }
  EXPECT_GT(changed, 0) << "no scene's best slide was vetoed: the test shows nothing";
}

// With lookahead_value: the simulated object of highest r + gamma V(s').
TEST(ActLookaheadTest, ValueTakesTheHighestSimulatedReturn) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, false);
  PerObjectTd3Agent looking = rig.agent(6, true);
  SlideEnv env(rig.env_config), fresh(rig.env_config);
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int k : q_order(c0)) {
      const StepResult r = slide_of(env, plain, c0, k, fresh);
      if (r.end == EpisodeEnd::kSuccess) { best = k; break; }
      double score = r.reward.total;
      if (!r.done()) {
        const ActionChoice next = choose(plain, rig.obs, fresh);
        double v = -std::numeric_limits<double>::infinity();
        for (float q : next.q) if (!std::isnan(q)) v = std::max(v, double(q));
        score += looking.config().lookahead_discount * (std::isfinite(v) ? v : 0.0);
      }
      if (score > best_score) { best = k; best_score = score; }
    }
    EXPECT_EQ(choose(looking, rig.obs, env).object, best) << "scene " << seed;
  }
}

// max_k Q1 at fresh's state without vetoes, as the look-ahead's V(s').
double value_at(PerObjectTd3Agent& agent, ObservationBuilder& obs, const SlideEnv& env) {
  std::vector<float> x(env.states().size() * obs.object_dim());
  obs.build(env.scene(), env.states(), x.data());
  std::mt19937_64 rng(0);
  const ActionChoice c = agent.act(x.data(), static_cast<int>(env.states().size()), {}, rng);
  double v = -std::numeric_limits<double>::infinity();
  for (float q : c.q) if (!std::isnan(q)) v = std::max(v, double(q));
  return std::isfinite(v) ? v : 0.0;
}

// Brute force of the depth-d search: the best of c's `width` objects of
// highest Q1 slid from env's state, each scored by r + gamma times the same
// search one level shallower at its result (V at the last level).
std::pair<int, double> searched(PerObjectTd3Agent& agent, ObservationBuilder& obs,
                                const SlideEnv& env, const ActionChoice& c, int width, int depth,
                                double gamma) {
  const std::vector<int> order = q_best(c, static_cast<size_t>(width));
  std::pair<int, double> best{-1, -std::numeric_limits<double>::infinity()};
  for (int k : order) {
    SlideEnv fresh(env.config());
    const StepResult r = slide_of(env, agent, c, k, fresh);
    double score = r.reward.total;
    if (r.end == EpisodeEnd::kSuccess) return {k, score};
    if (!r.done()) {
      double below = value_at(agent, obs, fresh);
      if (depth > 1) {
        const ActionChoice next = choose(agent, obs, fresh);
        below = next.object >= 0 ? searched(agent, obs, fresh, next, width, depth - 1, gamma).second
                                 : 0.0;
      }
      score += gamma * below;
    }
    if (score > best.second) best = {k, score};
  }
  return best;
}

// lookahead_depth 2: the choice of a brute-force two-slide search, and on
// some scene not the one-slide choice (else the test shows nothing).
TEST(ActLookaheadTest, DepthTwoTakesTheBestTwoSlideReturn) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Agent one = rig.agent(3, true);
  PerObjectTd3Agent two = rig.agent(3, true, 2);
  SlideEnv env(rig.env_config);
  int differs = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    const int expected =
        searched(plain, rig.obs, env, c0, 3, 2, two.config().lookahead_discount).first;
    ASSERT_EQ(choose(two, rig.obs, env).object, expected) << "scene " << seed;
    differs += choose(one, rig.obs, env).object != expected ? 1 : 0;
  }
  EXPECT_GT(differs, 0) << "two slides deep chose as one slide deep on every scene";
}

// The by-value score of a rollout: the slide's reward `first` plus the
// discounted return of `rollout` greedy steps in `fresh` and V where they end.
double brute_value(PerObjectTd3Agent& plain, ObservationBuilder& obs, SlideEnv& fresh, StepResult r,
                   int rollout) {
  const double gamma = plain.config().lookahead_discount;
  double score = r.reward.total, scale = gamma;
  for (int i = 0; i < rollout && !r.done(); ++i) {
    const ActionChoice a = choose(plain, obs, fresh);
    r = fresh.step(plain.to_slide(a));
    score += scale * r.reward.total;
    scale *= gamma;
  }
  if (!r.done()) score += scale * value_at(plain, obs, fresh);
  return score;
}

// lookahead_rollout 3: each candidate scored by its slide's reward plus the
// discounted return of three greedy steps after it and V where they end.
TEST(ActLookaheadTest, RolloutScoresByTheGreedyReturnAfterTheSlide) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Agent one = rig.agent(3, true);
  PerObjectTd3Agent rolling = rig.agent(3, true, 1, 3);
  SlideEnv env(rig.env_config);
  int differs = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    const std::vector<int> order = q_best(c0, 3);
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (int k : order) {
      SlideEnv fresh(env.config());
      const StepResult r = slide_of(env, plain, c0, k, fresh);
      if (r.end == EpisodeEnd::kSuccess) { best = k; break; }
      const double score = brute_value(plain, rig.obs, fresh, r, 3);
      if (score > best_score) { best = k; best_score = score; }
    }
    ASSERT_EQ(choose(rolling, rig.obs, env).object, best) << "scene " << seed;
    differs += choose(one, rig.obs, env).object != best ? 1 : 0;
  }
  EXPECT_GT(differs, 0) << "the rollout chose as V(s') alone on every scene";
}

// lookahead_actions with rollout 3: each candidate scored by 1 + the least
// j + h(s_j) over the greedy steps after it (a fall ends them; a success at
// step j is j), h the expert's cost-to-go; a slide that drops something
// never wins; the fewest estimated actions win.
double brute_actions(PerObjectTd3Agent& plain, ObservationBuilder& obs, SlideEnv& fresh,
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
Fewest fewest_of(PerObjectTd3Agent& plain, ObservationBuilder& obs, const SlideEnv& env,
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

TEST(ActLookaheadTest, ActionsTakeTheFewestEstimatedActions) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Agent by_value = rig.agent(3, true, 1, 3);
  PerObjectTd3Agent counting = rig.agent(3, true, 1, 3, true);
  SlideEnv env(rig.env_config);
  int differs = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    const std::vector<int> order = q_best(c0, 3);
    int best = -1;
    double fewest = std::numeric_limits<double>::infinity();
    for (int k : order) {
      SlideEnv fresh(env.config());
      const StepResult r = slide_of(env, plain, c0, k, fresh);
      const double actions = brute_actions(plain, rig.obs, fresh, r, 3);
      if (r.end == EpisodeEnd::kSuccess) { best = k; break; }
      if (actions < fewest) { best = k; fewest = actions; }
    }
    if (best < 0) best = c0.object;  // every candidate dropped something
    ASSERT_EQ(choose(counting, rig.obs, env).object, best) << "scene " << seed;
    differs += choose(by_value, rig.obs, env).object != best ? 1 : 0;
  }
  EXPECT_GT(differs, 0) << "counting actions chose as the critic's value on every scene";
}

// lookahead_actions_slack 1: of the candidates within one estimated action
// of the fewest (none that drops something), the one of highest by-value
// score; on some scene not the fewest actions' choice.
TEST(ActLookaheadTest, ActionsWithASlackTakeTheBestValueNearTheFewest) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Agent counting = rig.agent(3, true, 1, 3, true);
  PerObjectTd3Config c = rig.config(3, true, 1, 3, true);
  c.lookahead_actions_slack = 1.0;
  PerObjectTd3Agent slack = rig.agent(c);
  SlideEnv env(rig.env_config);
  int differs = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    const std::vector<int> order = q_best(c0, 3);
    std::vector<std::pair<double, double>> scores;  // actions, value
    int success = -1;
    for (int k : order) {
      SlideEnv counted(env.config()), valued(env.config());
      const StepResult r = slide_of(env, plain, c0, k, counted);
      if (r.end == EpisodeEnd::kSuccess) { success = k; break; }
      scores.emplace_back(brute_actions(plain, rig.obs, counted, r, 3),
                          brute_value(plain, rig.obs, valued, slide_of(env, plain, c0, k, valued), 3));
    }
    int best = success >= 0 ? success : c0.object;
    if (success < 0) {
      double fewest = std::numeric_limits<double>::infinity();
      for (const auto& [a, v] : scores) fewest = std::min(fewest, a);
      double value = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < scores.size(); ++i) {
        const auto& [a, v] = scores[i];
        if (std::isfinite(a) && a <= fewest + 1.0 && v > value) { best = order[i]; value = v; }
      }
    }
    ASSERT_EQ(choose(slack, rig.obs, env).object, best) << "scene " << seed;
    differs += choose(counting, rig.obs, env).object != best ? 1 : 0;
  }
  EXPECT_GT(differs, 0) << "the slack chose as the fewest actions on every scene";
}

// lookahead_expert: the scripted expert's act joins the candidates (here
// the agent's best object by Q1 and the expert's act, in estimated actions);
// on some scene the expert's act wins.
TEST(ActLookaheadTest, TheExpertsActJoinsTheCandidates) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Config c = rig.config(1, true, 1, 3, true);
  c.lookahead_expert = true;
  PerObjectTd3Agent joined = rig.agent(c);
  SlideEnv env(rig.env_config);
  int expert_won = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    ScriptedExpert expert;
    expert.begin_episode(env, 0);
    const SlideAction e = expert.act(env);
    ActionChoice by_expert = c0;
    by_expert.object = e.object;
    plain.encode(e.distance, e.angle, by_expert.a_d, by_expert.a_theta);
    const ActionChoice best = fewest_of(plain, rig.obs, env, {c0, by_expert}).choice;
    const ActionChoice got = choose(joined, rig.obs, env);
    ASSERT_EQ(got.object, best.object) << "scene " << seed;
    ASSERT_EQ(got.a_d, best.a_d) << "scene " << seed;
    ASSERT_EQ(got.a_theta, best.a_theta) << "scene " << seed;
    expert_won += got.a_d == by_expert.a_d && got.object == by_expert.object ? 1 : 0;
  }
  EXPECT_GT(expert_won, 0) << "the expert's act never won";
}

// lookahead_refine_d: the chosen candidate's a_d moved by +-0.3 joins the
// candidates (here the best object by Q1, in estimated actions); on some
// scene a refinement wins.
TEST(ActLookaheadTest, RefinementsOfTheChosenSlideCompeteWithIt) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Config c = rig.config(1, true, 1, 3, true);
  c.lookahead_refine_d = {0.3};
  PerObjectTd3Agent refined = rig.agent(c);
  SlideEnv env(rig.env_config);
  int refinement_won = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    std::vector<ActionChoice> slides{c0};
    for (const float offset : {0.3f, -0.3f}) {
      slides.push_back(c0);
      slides.back().a_d = std::clamp(c0.a_d + offset, -1.f, 1.f);
    }
    // A chosen slide that drops something has nothing to refine.
    const bool lost = !std::isfinite(fewest_of(plain, rig.obs, env, {c0}).actions);
    const ActionChoice best = lost ? c0 : fewest_of(plain, rig.obs, env, slides).choice;
    const ActionChoice got = choose(refined, rig.obs, env);
    ASSERT_EQ(got.object, best.object) << "scene " << seed;
    ASSERT_EQ(got.a_d, best.a_d) << "scene " << seed;
    ASSERT_EQ(got.a_theta, best.a_theta) << "scene " << seed;
    refinement_won += got.a_d != c0.a_d ? 1 : 0;
  }
  EXPECT_GT(refinement_won, 0) << "no refinement ever won";
}

// `slides` plus `w`'s a_d moved by +-offset (clamped) where not among them.
void add_untried(std::vector<ActionChoice>& slides, const ActionChoice& w, float offset) {
  for (const float o : {offset, -offset}) {
    ActionChoice v = w;
    v.a_d = std::clamp(w.a_d + o, -1.f, 1.f);
    bool seen = false;
    for (const ActionChoice& t : slides) {
      seen = seen || (t.object == v.object && std::abs(t.a_d - v.a_d) < 1e-5f);
    }
    if (!seen) slides.push_back(v);
  }
}

// lookahead_refine_rounds 2: when a refinement of the chosen slide wins
// (a_d moved by +-0.3), its own untried refinements join; the choice is the
// fewest of all the slides so tried, simulated independently; on some scene
// the second round's slide wins.
TEST(ActLookaheadTest, ARefinementThatWinsIsRefinedAgain) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Config c = rig.config(1, true, 1, 3, true);
  c.lookahead_refine_d = {0.3};
  c.lookahead_refine_theta = {};
  c.lookahead_refine_rounds = 2;
  PerObjectTd3Agent refined = rig.agent(c);
  SlideEnv env(rig.env_config);
  int second_round_won = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    std::vector<ActionChoice> slides{c0};
    add_untried(slides, c0, 0.3f);
    const size_t first_round = slides.size();
    const bool lost = !std::isfinite(fewest_of(plain, rig.obs, env, {c0}).actions);
    Fewest best = lost ? Fewest{c0} : fewest_of(plain, rig.obs, env, slides);
    if (!lost && !best.success && best.choice.a_d != c0.a_d) {
      add_untried(slides, best.choice, 0.3f);
      best = fewest_of(plain, rig.obs, env, slides);
    }
    const ActionChoice got = choose(refined, rig.obs, env);
    ASSERT_EQ(got.object, best.choice.object) << "scene " << seed;
    ASSERT_EQ(got.a_d, best.choice.a_d) << "scene " << seed;
    for (size_t i = first_round; i < slides.size(); ++i) {
      second_round_won += got.a_d == slides[i].a_d ? 1 : 0;
    }
  }
  EXPECT_GT(second_round_won, 0) << "no second round's refinement ever won";
}

// lookahead_refine_top 2: the candidate of second fewest estimated actions
// is refined too (a_d moved by +-0.3; here the 3 best objects by Q1); the
// choice is the fewest of all the slides, simulated independently; on some
// scene (the 11th of these) a refinement of the second wins.
TEST(ActLookaheadTest, TheNextBestCandidateIsRefinedToo) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Config c = rig.config(3, true, 1, 3, true);
  c.lookahead_refine_d = {0.3};
  c.lookahead_refine_theta = {};
  c.lookahead_refine_top = 2;
  PerObjectTd3Agent refined = rig.agent(c);
  SlideEnv env(rig.env_config);
  int second_won = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    std::vector<ActionChoice> slides;
    for (int k : q_best(c0, 3)) {
      slides.push_back(c0);
      slides.back().object = k;
      slides.back().a_d = c0.proposals[2 * k];
      slides.back().a_theta = c0.proposals[2 * k + 1];
    }
    bool succeeded = false;
    std::vector<double> actions;  // of each candidate slid, up to a success
    for (const ActionChoice& s : slides) {
      const Fewest f = fewest_of(plain, rig.obs, env, {s});
      actions.push_back(f.actions);
      if (f.success) { succeeded = true; break; }
    }
    std::vector<size_t> order;  // the candidates of finite estimate, fewest first
    for (size_t i = 0; i < actions.size(); ++i) {
      if (std::isfinite(actions[i])) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&actions](size_t a, size_t b) { return actions[a] < actions[b]; });
    size_t second_from = slides.size();
    if (!succeeded && !order.empty()) {
      add_untried(slides, slides[order[0]], 0.3f);
      second_from = slides.size();
      if (order.size() > 1) add_untried(slides, slides[order[1]], 0.3f);
    }
    const bool none = order.empty() && !succeeded;  // every candidate dropped something
    const ActionChoice want = none ? c0 : fewest_of(plain, rig.obs, env, slides).choice;
    const ActionChoice got = choose(refined, rig.obs, env);
    ASSERT_EQ(got.object, want.object) << "scene " << seed;
    ASSERT_EQ(got.a_d, want.a_d) << "scene " << seed;
    for (size_t i = second_from; i < slides.size(); ++i) {
      second_won += got.object == slides[i].object && got.a_d == slides[i].a_d ? 1 : 0;
    }
  }
  EXPECT_GT(second_won, 0) << "no refinement of the second candidate ever won";
}

TEST(ActLookaheadTest, AnExploringActIsTheAgentsOwn) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, false);
  PerObjectTd3Agent looking = rig.agent(6, false);
  SlideEnv env(rig.env_config);
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    env.reset(rig.scene(seed));
    for (const Exploration e : {Exploration{0.5, 0.0}, Exploration{0.0, 0.1}}) {
      const ActionChoice a = choose(plain, rig.obs, env, e, seed);
      const ActionChoice b = choose(looking, rig.obs, env, e, seed);
      EXPECT_EQ(a.object, b.object) << "scene " << seed;
      EXPECT_EQ(a.a_d, b.a_d) << "scene " << seed;
    }
  }
}

}  // namespace
}  // namespace flatslide
