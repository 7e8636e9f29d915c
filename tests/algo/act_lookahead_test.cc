// choose_action (flatslide/act_lookahead.h): with the look-ahead off it is
// the agent's act; with it on, the choice is checked here against slides
// simulated independently from the same state, on random scenes where an
// untrained agent's proposals often drop objects (table guard off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "flatslide/act_veto.h"
#include "lookahead_rig.h"

namespace flatslide {
namespace {

using testing::brute_actions;
using testing::choose;
using testing::fewest_of;
using testing::q_best;
using testing::q_order;
using testing::Rig;
using testing::slide_of;

bool acceptable(const SlideEnv& env, const StepResult& r, int k) {
  const Pose2& a = env.states()[k].pose;
  const Pose2& b = r.states[k].pose;
  return r.end == EpisodeEnd::kSuccess ||
         (r.primitive.executed && !r.primitive.unstable && !r.status.any_fell &&
          std::hypot(b.x - a.x, b.y - a.y) >= 0.001);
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
