// Every layer's backward against central finite differences, in double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "flatslide/nn/conv2d.h"
#include "flatslide/nn/layers.h"
#include "flatslide/nn/sequential.h"

namespace flatslide::nn {
namespace {

using MatD = Mat<double>;

MatD random_matrix(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  MatD m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
  return m;
}

// L = sum(R .* net(x)), so dL/dy = R.
double loss(Sequential<double>& net, const MatD& x, const MatD& r) {
  return (net.forward(x).array() * r.array()).sum();
}

double rel_error(double analytic, double numeric) {
  return std::abs(analytic - numeric) / std::max(std::abs(analytic) + std::abs(numeric), 1e-4);
}

// Worst relative error over every parameter element and every input element.
double worst_gradient_error(Sequential<double>& net, int batch, uint64_t seed) {
  std::mt19937_64 rng(seed);
  net.init(seed);
  const MatD x = random_matrix(net.in_dim(), batch, rng);
  const MatD r = random_matrix(net.out_dim(), batch, rng);
  net.forward(x);
  net.zero_grad();
  const MatD dx = net.backward(r);
  const double h = 1e-5;
  double worst = 0;
  for (const ParamView<double>& p : net.params()) {
    for (int64_t i = 0; i < p.size; ++i) {
      const double saved = p.data[i];
      p.data[i] = saved + h;
      const double up = loss(net, x, r);
      p.data[i] = saved - h;
      const double down = loss(net, x, r);
      p.data[i] = saved;
      worst = std::max(worst, rel_error(p.grad[i], (up - down) / (2 * h)));
    }
  }
  MatD xp = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    xp.data()[i] = x.data()[i] + h;
    const double up = loss(net, xp, r);
    xp.data()[i] = x.data()[i] - h;
    const double down = loss(net, xp, r);
    xp.data()[i] = x.data()[i];
    worst = std::max(worst, rel_error(dx.data()[i], (up - down) / (2 * h)));
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", worst);
  testing::Test::RecordProperty("worst_relative_error", text);
  return worst;
}

constexpr double kTolerance = 1e-6;  // measured worst: about 5e-8

TEST(GradientCheck, LinearBackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Linear<double>>(5, 4);
  EXPECT_LT(worst_gradient_error(net, /*batch=*/3, /*seed=*/1), kTolerance);
}

TEST(GradientCheck, ReluBackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Linear<double>>(5, 6);
  net.emplace<ReLU<double>>(6);
  EXPECT_LT(worst_gradient_error(net, /*batch=*/4, /*seed=*/2), kTolerance);
}

TEST(GradientCheck, TanhBackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Linear<double>>(5, 6);
  net.emplace<Tanh<double>>(6);
  EXPECT_LT(worst_gradient_error(net, /*batch=*/4, /*seed=*/3), kTolerance);
}

TEST(GradientCheck, LayerNormBackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Linear<double>>(5, 7);
  net.emplace<LayerNorm<double>>(7);
  net.emplace<Linear<double>>(7, 3);  // makes gamma/beta gradients non-trivial
  EXPECT_LT(worst_gradient_error(net, /*batch=*/4, /*seed=*/4), kTolerance);
}

TEST(GradientCheck, Conv2dStride1BackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Conv2d<double>>(Conv2dShape{.in_channels = 2,
                                          .height = 5,
                                          .width = 6,
                                          .out_channels = 3,
                                          .kernel = 3,
                                          .stride = 1,
                                          .pad = 1});
  EXPECT_LT(worst_gradient_error(net, /*batch=*/2, /*seed=*/5), kTolerance);
}

TEST(GradientCheck, Conv2dStride2BackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  net.emplace<Conv2d<double>>(Conv2dShape{.in_channels = 3,
                                          .height = 8,
                                          .width = 7,
                                          .out_channels = 2,
                                          .kernel = 3,
                                          .stride = 2,
                                          .pad = 1});
  EXPECT_LT(worst_gradient_error(net, /*batch=*/2, /*seed=*/6), kTolerance);
}

TEST(GradientCheck, WholeConvMlpBackwardMatchesFiniteDifferences) {
  Sequential<double> net;
  auto& conv = net.emplace<Conv2d<double>>(Conv2dShape{.in_channels = 2,
                                                       .height = 6,
                                                       .width = 6,
                                                       .out_channels = 3,
                                                       .kernel = 3,
                                                       .stride = 2,
                                                       .pad = 1});
  net.emplace<ReLU<double>>(conv.out_dim());
  net.emplace<Linear<double>>(conv.out_dim(), 8);
  net.emplace<LayerNorm<double>>(8);
  net.emplace<Tanh<double>>(8);
  net.emplace<Linear<double>>(8, 2);
  EXPECT_LT(worst_gradient_error(net, /*batch=*/3, /*seed=*/7), kTolerance);
}

TEST(GradientCheck, GradientsAccumulateOverTwoBackwardPasses) {
  Sequential<double> net = make_mlp<double>({.in = 3, .hidden = {4}, .out = 2});
  net.init(8);
  std::mt19937_64 rng(8);
  const MatD x = random_matrix(3, 2, rng), r = random_matrix(2, 2, rng);
  net.zero_grad();
  net.forward(x);
  net.backward(r);
  const double once = net.params()[0].grad[0];
  net.forward(x);
  net.backward(r);
  EXPECT_DOUBLE_EQ(net.params()[0].grad[0], 2 * once);
}

}  // namespace
}  // namespace flatslide::nn
