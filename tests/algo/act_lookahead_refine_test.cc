// The look-ahead's refinements (flatslide/act_lookahead.h): the chosen
// slide's a_d moved by +-0.3 competes with it, in estimated actions; each
// choice is checked against the same slides simulated independently from the
// same state, with refine rounds and top as they widen the set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lookahead_rig.h"

namespace flatslide {
namespace {

using testing::candidate_for;
using testing::choose;
using testing::Fewest;
using testing::fewest_of;
using testing::q_best;
using testing::Rig;

// Counting estimated actions among the `lookahead` best objects by Q1 with
// rollout 3, the chosen slide refined in a_d alone by +-0.3.
PerObjectTd3Config refine_d_only(const Rig& rig, int lookahead) {
  PerObjectTd3Config c = rig.config(lookahead, true, 1, 3, true);
  c.lookahead_refine_d = {0.3};
  return c;
}

// lookahead_refine_d: the chosen candidate's a_d moved by +-0.3 joins the
// candidates (here the best object by Q1, in estimated actions); on some
// scene a refinement wins.
TEST(ActLookaheadTest, RefinementsOfTheChosenSlideCompeteWithIt) {
  Rig rig;
  PerObjectTd3Agent plain = rig.agent(0, true);
  PerObjectTd3Agent refined = rig.agent(refine_d_only(rig, 1));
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
  PerObjectTd3Config c = refine_d_only(rig, 1);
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
  PerObjectTd3Config c = refine_d_only(rig, 3);
  c.lookahead_refine_top = 2;
  PerObjectTd3Agent refined = rig.agent(c);
  SlideEnv env(rig.env_config);
  int second_won = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    env.reset(rig.scene(seed));
    const ActionChoice c0 = choose(plain, rig.obs, env);
    std::vector<ActionChoice> slides;
    for (int k : q_best(c0, 3)) slides.push_back(candidate_for(c0, k));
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

}  // namespace
}  // namespace flatslide
