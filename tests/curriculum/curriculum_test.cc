#include <gtest/gtest.h>

#include <utility>

#include <cmath>
#include <map>

#include "flatslide/curriculum.h"

namespace flatslide {
namespace {

CurriculumConfig small_window() {
  CurriculumConfig c;
  c.window = 10;
  return c;
}

// Reports a window of episodes at the current mu, `wins` of them successful.
void window_at_mu(CurriculumController& c, int wins, int size = 10) {
  for (int i = 0; i < size; ++i) c.report(c.mu(), i < wins);
}

TEST(CurriculumTest, MuRisesAfterAWindowAboveBetaHigh) {
  CurriculumController c(small_window(), 1);
  EXPECT_EQ(c.mu(), 2);
  window_at_mu(c, /*wins=*/9);
  EXPECT_EQ(c.mu(), 3);
  EXPECT_DOUBLE_EQ(c.zeta(), 0.9);
}

TEST(CurriculumTest, MuFallsBelowBetaLowAndStaysBetweenThresholds) {
  CurriculumController c(small_window(), 1);
  window_at_mu(c, 10);
  window_at_mu(c, 10);
  EXPECT_EQ(c.mu(), 4);
  window_at_mu(c, 6);  // 0.6: between 0.4 and 0.8
  EXPECT_EQ(c.mu(), 4);
  window_at_mu(c, 1);
  EXPECT_EQ(c.mu(), 3);
}

TEST(CurriculumTest, MuStaysWithinItsBounds) {
  CurriculumController c(small_window(), 1);
  window_at_mu(c, 0);
  EXPECT_EQ(c.mu(), 2);
  for (int i = 0; i < 20; ++i) window_at_mu(c, 10);
  EXPECT_EQ(c.mu(), 9);
}

TEST(CurriculumTest, OnlyEpisodesAtMuCountTowardZeta) {
  CurriculumController c(small_window(), 1);
  for (int i = 0; i < 9; ++i) c.report(/*objects=*/3, /*success=*/false);
  c.report(/*objects=*/2, /*success=*/true);  // the only one at mu = 2
  EXPECT_DOUBLE_EQ(c.zeta(), 1.0);
  EXPECT_EQ(c.mu(), 3);
}

TEST(CurriculumTest, ObjectCountDrawsStayInBounds) {
  CurriculumConfig cfg;
  cfg.sigma_alpha = 0.5;  // wide: many draws hit the truncation
  CurriculumController c(cfg, 7);
  for (int i = 0; i < 20000; ++i) {
    const int n = c.draw_objects();
    ASSERT_GE(n, cfg.min_objects);
    ASSERT_LE(n, cfg.max_objects);
  }
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(CurriculumTest, ObjectCountsFollowTheFlooredTruncatedNormal) {
  CurriculumConfig cfg;
  cfg.sigma_alpha = 0.25;  // sigma = 2 objects
  cfg.window = 5;
  CurriculumController c(cfg, 11);
  for (int i = 0; i < 3; ++i) window_at_mu(c, 5, 5);  // mu = 5
  ASSERT_EQ(c.mu(), 5);
  const double mu = 5, sigma = c.sigma(), lo = 2, hi = 10;
  const double mass = normal_cdf((hi - mu) / sigma) - normal_cdf((lo - mu) / sigma);
  const int draws = 40000;
  std::map<int, int> counts;
  for (int i = 0; i < draws; ++i) ++counts[c.draw_objects()];
  double chi2 = 0;
  for (int k = 2; k <= 9; ++k) {
    const double p = (normal_cdf((k + 1 - mu) / sigma) - normal_cdf((k - mu) / sigma)) / mass;
    const double expected = p * draws;
    chi2 += (counts[k] - expected) * (counts[k] - expected) / expected;
  }
  // 7 degrees of freedom: P(chi2 > 29.9) < 1e-4.
  EXPECT_LT(chi2, 29.9);
}

TEST(CurriculumTest, DemoProbabilityFollowsItsFormula) {
  CurriculumConfig cfg = small_window();
  CurriculumController c(cfg, 1);
  EXPECT_DOUBLE_EQ(c.demo_probability(), cfg.demo_eps_2);  // zeta 0: clipped at eps_2
  window_at_mu(c, 6);                                       // zeta 0.6
  EXPECT_NEAR(c.demo_probability(), std::clamp(1 - 0.6 / 0.8, 0.05, 0.5), 1e-12);
  window_at_mu(c, 9);                                       // zeta 0.9 >= alpha
  EXPECT_DOUBLE_EQ(c.demo_probability(), cfg.demo_eps_1);
}

TEST(CurriculumTest, NoDemoStartsAfterTheLimit) {
  CurriculumConfig cfg = small_window();
  cfg.demo_episodes_limit = 30;
  cfg.demo_eps_1 = cfg.demo_eps_2 = 1.0;  // always, while allowed
  CurriculumController c(cfg, 3);
  for (int i = 0; i < 60; ++i) {
    const EpisodePlan p = c.plan_episode();
    EXPECT_EQ(p.demo_start, i < 30) << i;
    c.report(p.objects, false);
  }
}

TEST(CurriculumTest, ExplorationDecaysOnlyOnceMuReachesTheMaximum) {
  CurriculumConfig cfg = small_window();
  CurriculumController c(cfg, 1);
  for (int i = 0; i < 6; ++i) window_at_mu(c, 10);  // mu 2 -> 8
  EXPECT_EQ(c.mu(), 8);
  EXPECT_DOUBLE_EQ(c.epsilon(), cfg.epsilon_start);
  EXPECT_DOUBLE_EQ(c.delta(), cfg.delta_start);
  window_at_mu(c, 10);  // reaches 9 at this window's end
  EXPECT_EQ(c.mu(), 9);
  window_at_mu(c, 10);
  EXPECT_NEAR(c.epsilon(), cfg.epsilon_start * std::pow(cfg.xi, 10), 1e-12);
  EXPECT_NEAR(c.delta(), cfg.delta_start * std::pow(cfg.xi, 10), 1e-12);
}

TEST(CurriculumTest, TargetsAreAThirdOrFollowThePapersRule) {
  CurriculumController third(small_window(), 1);
  EXPECT_EQ(third.targets_for(2), 1);
  EXPECT_EQ(third.targets_for(6), 2);
  EXPECT_EQ(third.targets_for(9), 3);
  CurriculumConfig cfg = small_window();
  cfg.targets = TargetRule::kPaper;
  CurriculumController paper(cfg, 1);
  window_at_mu(paper, 10);
  window_at_mu(paper, 10);  // mu 4: T = 3
  EXPECT_EQ(paper.targets_for(4), 3);
  window_at_mu(paper, 0);   // mu 3: T = 2
  EXPECT_EQ(paper.targets_for(9), 2);
}

TEST(CurriculumTest, StateRoundTripContinuesIdentically) {
  CurriculumController a(small_window(), 5);
  for (int i = 0; i < 25; ++i) {
    const EpisodePlan p = a.plan_episode();
    a.report(p.objects, i % 3 != 0);
  }
  CurriculumController b(small_window(), 999);
  b.restore(a.state());
  for (int i = 0; i < 40; ++i) {
    const EpisodePlan pa = a.plan_episode(), pb = b.plan_episode();
    ASSERT_EQ(pa.objects, pb.objects);
    ASSERT_EQ(pa.targets, pb.targets);
    ASSERT_EQ(pa.demo_start, pb.demo_start);
    a.report(pa.objects, i % 2 == 0);
    b.report(pb.objects, i % 2 == 0);
  }
  EXPECT_EQ(a.mu(), b.mu());
}

TEST(CurriculumTest, InconsistentStateIsRefused) {
  CurriculumController c(small_window(), 1);
  CurriculumState s = c.state();
  s.mu = 12;
  EXPECT_THROW(c.restore(s), std::invalid_argument);
  for (auto [epsilon, delta] : {std::pair{-0.1, 0.1}, {1.5, 0.1}, {0.1, -1.0}, {0.1, 2.5}}) {
    CurriculumState t = c.state();
    t.epsilon = epsilon;
    t.delta = delta;
    EXPECT_THROW(c.restore(t), std::invalid_argument) << epsilon << " " << delta;
  }
  CurriculumConfig bad;
  bad.beta_low = 0.9;
  EXPECT_THROW(CurriculumController(bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
