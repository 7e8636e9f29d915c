#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flatslide/critic_input.h"
#include "flatslide/object_features.h"

namespace flatslide {
namespace {

constexpr int kDim = kObjectFeatureSize;

// Observation columns with known edge margins (decimetres).
nn::Mat<float> columns() {
  nn::Mat<float> x = nn::Mat<float>::Zero(kDim, 2);
  x(kFeatToXMin, 0) = 1.5f, x(kFeatToXMax, 0) = 0.5f, x(kFeatToYMin, 0) = 2.0f,
                 x(kFeatToYMax, 0) = 1.2f;
  x(kFeatToXMin, 1) = 3.0f, x(kFeatToXMax, 1) = 1.0f, x(kFeatToYMin, 1) = 0.4f,
                 x(kFeatToYMax, 1) = 2.8f;
  return x;
}

// Slide 0.1 m along +x (a_d = 0 is the middle of [0.02, 0.18] m, theta 0):
// the centroid would end 1 dm further from x_min and 1 dm closer to x_max,
// past it by 0.5 dm.
TEST(CriticInputTest, DisplacementAndMarginsAfterTheSlide) {
  const CriticInput in(true, 0.02, 0.18);
  nn::Mat<float> a(2, 2);
  a << 0.0f, 1.0f,   // a_d: 0.10 m, 0.18 m
      0.0f, 0.5f;    // a_theta: 0, pi / 2
  nn::Mat<float> out;
  in.build(a, columns(), {0, 1}, out);
  ASSERT_EQ(out.rows(), 9);
  EXPECT_FLOAT_EQ(out(0, 0), 0.0f);
  EXPECT_NEAR(out(3, 0), 1.0f, 1e-6);   // dx, dm
  EXPECT_NEAR(out(4, 0), 0.0f, 1e-6);
  EXPECT_NEAR(out(5, 0), 2.5f, 1e-6);   // to x_min after
  EXPECT_NEAR(out(6, 0), -0.5f, 1e-6);  // to x_max after: past the edge
  EXPECT_NEAR(out(7, 0), 2.0f, 1e-6);
  EXPECT_NEAR(out(8, 0), 1.2f, 1e-6);
  // Object 1, 0.18 m along +y.
  EXPECT_NEAR(out(3, 1), 0.0f, 1e-6);
  EXPECT_NEAR(out(4, 1), 1.8f, 1e-6);
  EXPECT_NEAR(out(7, 1), 2.2f, 1e-6);
  EXPECT_NEAR(out(8, 1), 1.0f, 1e-6);
  const CriticInput plain(false, 0.02, 0.18);
  plain.build(a, columns(), {0, 1}, out);
  EXPECT_EQ(out.rows(), 3);
}

// backward() against central differences of L = sum(w .* build(a)).
TEST(CriticInputTest, BackwardMatchesFiniteDifferences) {
  for (bool displacement : {false, true}) {
    const CriticInput in(displacement, 0.01, 0.15);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    nn::Mat<float> a(2, 3);
    for (int i = 0; i < a.size(); ++i) a.data()[i] = u(rng);
    const std::vector<int> cols = {1, 0, 1};
    nn::Mat<float> w(in.rows(), 3);
    for (int i = 0; i < w.size(); ++i) w.data()[i] = u(rng);
    nn::Mat<float> d_a;
    in.backward(a, w, d_a);
    const auto loss = [&](const nn::Mat<float>& at) {
      nn::Mat<float> out;
      in.build(at, columns(), cols, out);
      return double(w.cwiseProduct(out).sum());
    };
    for (int i = 0; i < a.size(); ++i) {
      nn::Mat<float> hi = a, lo = a;
      const float h = 1e-3f;
      hi.data()[i] += h;
      lo.data()[i] -= h;
      const double numeric = (loss(hi) - loss(lo)) / (2 * h);
      EXPECT_NEAR(d_a.data()[i], numeric, 2e-3 * std::max(1.0, std::abs(numeric)))
          << "entry " << i << (displacement ? " with" : " without") << " displacement";
    }
  }
}

}  // namespace
}  // namespace flatslide
