// The Q-filtered behaviour-cloning term of the actor loss
// (common/algo/include/flatslide/behaviour_clone.h).
#include "flatslide/behaviour_clone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace flatslide {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BehaviourCloneTest, HandComputedLossAndGradient) {
  // e_d = 0.5, e_theta = pi (0 - 0.5) = -pi / 2: loss = w (0.25 + 2 - 2 cos(-pi/2)).
  const CloneResult r = behaviour_clone({{0.5f, 0.0f, 0.0f, 0.5f, 1.0f, 0.0f}}, 2.0);
  EXPECT_EQ(r.cloned, 1);
  EXPECT_NEAR(r.loss, 2.0 * 2.25, 1e-5);
  EXPECT_NEAR(r.grad[0].d_a_d, 2.0 * 2 * 0.5, 1e-5);
  EXPECT_NEAR(r.grad[0].d_a_theta, 2.0 * 2 * kPi * std::sin(-kPi / 2), 1e-5);
}

TEST(BehaviourCloneTest, OnlySamplesTheCriticRatesAboveThePolicyAreCloned) {
  const std::vector<CloneSample> samples = {
      {0.1f, 0.2f, 0.9f, -0.4f, -3.0f, -2.0f},  // stored worse: filtered out
      {0.1f, 0.2f, 0.9f, -0.4f, -2.0f, -2.0f},  // equal: filtered out (strict)
      {0.1f, 0.2f, 0.9f, -0.4f, -1.0f, -2.0f},  // stored better: cloned
  };
  const CloneResult r = behaviour_clone(samples, 1.0);
  EXPECT_EQ(r.cloned, 1);
  EXPECT_EQ(r.grad[0].d_a_d, 0.0f);
  EXPECT_EQ(r.grad[1].d_a_theta, 0.0f);
  EXPECT_LT(r.grad[2].d_a_d, 0.0f);  // a_d below the stored one: descent raises it
  // Normalised by all samples, not only the cloned one: a third of one sample's loss.
  const CloneResult alone = behaviour_clone({samples[2]}, 1.0);
  EXPECT_NEAR(r.loss, alone.loss / 3, 1e-6);
}

TEST(BehaviourCloneTest, AnUnfilteredSampleIsClonedEvenWhereTheCriticPrefersThePolicy) {
  CloneSample s{0.1f, 0.2f, 0.9f, -0.4f, -3.0f, -2.0f};
  EXPECT_EQ(behaviour_clone({s}, 1.0).cloned, 0);
  s.unfiltered = true;
  const CloneResult r = behaviour_clone({s}, 1.0);
  EXPECT_EQ(r.cloned, 1);
  EXPECT_LT(r.grad[0].d_a_d, 0.0f);
}

TEST(BehaviourCloneTest, NoWeightOrNoSamplesIsNoTerm) {
  const CloneResult off = behaviour_clone({{0.5f, 0.5f, -0.5f, -0.5f, 1.0f, 0.0f}}, 0.0);
  EXPECT_EQ(off.loss, 0.0);
  EXPECT_EQ(off.cloned, 0);
  EXPECT_EQ(off.grad[0].d_a_d, 0.0f);
  EXPECT_EQ(behaviour_clone({}, 1.0).loss, 0.0);
}

TEST(BehaviourCloneTest, AnglesNearPlusAndMinusPiAreClose) {
  // theta 0.99 pi against -0.99 pi: 0.02 pi apart across the wrap.
  const CloneResult r = behaviour_clone({{0.0f, 0.99f, 0.0f, -0.99f, 1.0f, 0.0f}}, 1.0);
  EXPECT_NEAR(r.loss, 2 - 2 * std::cos(0.02 * kPi), 1e-4);
  // Descent moves a_theta up, toward +1 = -1, the short way round.
  EXPECT_LT(r.grad[0].d_a_theta, 0.0f);
}

TEST(BehaviourCloneTest, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<CloneSample> samples(16);
  for (auto& s : samples) s = {u(rng), u(rng), u(rng), u(rng), 1.0f, 0.0f};
  const double w = 1.5;
  const CloneResult r = behaviour_clone(samples, w);
  const float h = 1e-3f;
  for (size_t b = 0; b < samples.size(); ++b) {
    for (int which = 0; which < 2; ++which) {
      auto plus = samples, minus = samples;
      (which == 0 ? plus[b].a_d : plus[b].a_theta) += h;
      (which == 0 ? minus[b].a_d : minus[b].a_theta) -= h;
      const double fd = (behaviour_clone(plus, w).loss - behaviour_clone(minus, w).loss) / (2 * h);
      const float g = which == 0 ? r.grad[b].d_a_d : r.grad[b].d_a_theta;
      EXPECT_NEAR(g, fd, 2e-3 + 1e-2 * std::abs(fd)) << "sample " << b << " component " << which;
    }
  }
}

}  // namespace
}  // namespace flatslide
