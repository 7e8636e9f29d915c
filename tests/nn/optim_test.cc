// Adam, gradient clipping, soft update, MSE and seeded determinism.
#include "flatslide/nn/optim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "flatslide/nn/init.h"

namespace flatslide::nn {
namespace {

using MatF = Mat<float>;

// A free parameter vector with its gradient, viewed like a network tensor.
struct Free {
  Vec<double> p, g;
  explicit Free(Vec<double> init) : p(std::move(init)), g(Vec<double>::Zero(p.size())) {}
  std::vector<ParamView<double>> views() {
    return {{"p", {p.size()}, p.data(), g.data(), p.size()}};
  }
};

TEST(Adam, ConvergesToTheMinimumOfAQuadratic) {
  // f(p) = sum a_i (p_i - c_i)^2, badly scaled on purpose.
  const Vec<double> a = (Vec<double>(4) << 1, 10, 100, 0.1).finished();
  const Vec<double> c = (Vec<double>(4) << 1, -2, 0.5, 3).finished();
  Free x(Vec<double>::Zero(4));
  Adam<double> adam(x.views(), {.lr = 0.05});
  for (int t = 0; t < 4000; ++t) {
    if (t == 3000) adam.set_lr(0.001);
    x.g = 2 * a.cwiseProduct(x.p - c);
    adam.step();
  }
  EXPECT_LT((x.p - c).cwiseAbs().maxCoeff(), 1e-3) << x.p.transpose();
  EXPECT_EQ(adam.steps(), 4000);
}

TEST(Adam, FirstStepMovesEachParameterByTheLearningRate) {
  Free x((Vec<double>(3) << 0, 0, 0).finished());
  Adam<double> adam(x.views(), {.lr = 0.1});
  x.g << 5, -0.2, 300;
  adam.step();
  // Bias correction makes the first step lr * g / |g| (up to eps).
  EXPECT_NEAR(x.p(0), -0.1, 1e-8);
  EXPECT_NEAR(x.p(1), 0.1, 1e-8);
  EXPECT_NEAR(x.p(2), -0.1, 1e-8);
}

TEST(Adam, SecondStepMatchesTheBiasCorrectedFormula) {
  Free x((Vec<double>(1) << 1.0).finished());
  const AdamConfig cfg{.lr = 0.01, .beta1 = 0.8, .beta2 = 0.9, .eps = 1e-3};
  Adam<double> adam(x.views(), cfg);
  x.g << 2.0;
  adam.step();
  const double p1 = x.p(0);
  x.g << -1.0;
  adam.step();
  const double m = 0.8 * (0.2 * 2.0) + 0.2 * -1.0;
  const double v = 0.9 * (0.1 * 4.0) + 0.1 * 1.0;
  const double mhat = m / (1 - 0.8 * 0.8), vhat = v / (1 - 0.9 * 0.9);
  EXPECT_NEAR(x.p(0), p1 - 0.01 * mhat / (std::sqrt(vhat) + 1e-3), 1e-12);
}

TEST(Adam, DecoupledWeightDecayShrinksParametersWithoutGradient) {
  Free x((Vec<double>(2) << 2.0, -4.0).finished());
  Adam<double> adam(x.views(), {.lr = 0.1, .weight_decay = 0.5});
  adam.step();  // zero gradient: only decay acts
  EXPECT_DOUBLE_EQ(x.p(0), 2.0 * 0.95);
  EXPECT_DOUBLE_EQ(x.p(1), -4.0 * 0.95);
}

TEST(Adam, RejectsAnOutOfRangeConfig) {
  Free x(Vec<double>::Zero(1));
  EXPECT_THROW(Adam<double>(x.views(), {.lr = 0}), std::invalid_argument);
  EXPECT_THROW(Adam<double>(x.views(), {.beta1 = 1.0}), std::invalid_argument);
  EXPECT_THROW(Adam<double>(x.views(), {.eps = -1}), std::invalid_argument);
}

TEST(ClipGradNorm, ScalesAllGradientsToTheMaximumNorm) {
  Free x(Vec<double>::Zero(2)), y(Vec<double>::Zero(1));
  x.g << 3, 4;  // together with y: norm sqrt(9 + 16 + 144) = 13
  y.g << 12;
  std::vector<ParamView<double>> views = x.views();
  views.push_back(y.views()[0]);
  EXPECT_DOUBLE_EQ(clip_grad_norm(views, /*max_norm=*/1.0), 13.0);
  EXPECT_NEAR(grad_norm(views), 1.0, 1e-6);
  EXPECT_NEAR(x.g(0) / x.g(1), 0.75, 1e-12);  // direction kept
  EXPECT_NEAR(y.g(0), 12.0 / 13.0, 1e-6);
}

TEST(ClipGradNorm, LeavesGradientsBelowTheMaximumUnchanged) {
  Free x(Vec<double>::Zero(2));
  x.g << 0.3, 0.4;
  EXPECT_DOUBLE_EQ(clip_grad_norm(x.views(), 1.0), 0.5);
  EXPECT_EQ(x.g(0), 0.3);
  EXPECT_EQ(x.g(1), 0.4);
}

TEST(SoftUpdate, MovesTheTargetTowardTheSourceByTau) {
  const MlpSpec spec{.in = 3, .hidden = {5}, .out = 2};
  Sequential<float> source = make_mlp<float>(spec), target = make_mlp<float>(spec);
  source.init(1);
  target.init(2);
  const Vec<float> before = Eigen::Map<const Vec<float>>(target.params()[0].data, 15);
  soft_update(target, source, /*tau=*/0.1);
  for (int i = 0; i < 15; ++i) {
    const float expected = 0.1f * source.params()[0].data[i] + 0.9f * before(i);
    EXPECT_NEAR(target.params()[0].data[i], expected, 1e-7);
  }
  soft_update(target, source, /*tau=*/1.0);
  EXPECT_EQ(std::memcmp(target.params()[2].data, source.params()[2].data, 10 * sizeof(float)), 0);
}

TEST(SoftUpdate, RejectsADifferentArchitecture) {
  Sequential<float> a = make_mlp<float>({.in = 3, .hidden = {5}, .out = 2});
  Sequential<float> b = make_mlp<float>({.in = 3, .hidden = {6}, .out = 2});
  EXPECT_THROW(soft_update(a, b, 0.5), std::invalid_argument);
  EXPECT_THROW(soft_update(a, a, 1.5), std::invalid_argument);
}

TEST(MseLoss, ReturnsTheMeanSquareAndItsGradient) {
  MatF pred(1, 2), target(1, 2), grad;
  pred << 1, 3;
  target << 0, 1;
  EXPECT_FLOAT_EQ(mse_loss<float>(pred, target, grad), (1.f + 4.f) / 2);
  EXPECT_FLOAT_EQ(grad(0, 0), 1.f);
  EXPECT_FLOAT_EQ(grad(0, 1), 2.f);
}

TEST(Init, UsesTheDocumentedPortableTransformOfMt19937_64) {
  Sequential<float> net = make_mlp<float>({.in = 4, .hidden = {}, .out = 1});
  net.init(/*seed=*/42);
  std::mt19937_64 rng(42);
  const double first = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  EXPECT_EQ(net.params()[0].data[0], static_cast<float>((2 * first - 1) * 0.5));
  // mt19937_64's output is fixed by the standard; so is this value.
  EXPECT_EQ(std::mt19937_64(42)(), 13930160852258120406ull);
}

// Trains `net` K Adam steps on fixed data; returns all weights.
std::vector<float> train(uint64_t seed, int steps) {
  Sequential<float> net =
      make_mlp<float>({.in = 6, .hidden = {16, 16}, .out = 2, .layer_norm = true});
  net.init(seed);
  Adam<float> adam(net.params(), {.lr = 1e-2});
  std::mt19937_64 rng(99);
  MatF x(6, 32), y(2, 32), grad;
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(uniform01(rng));
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = static_cast<float>(uniform01(rng));
  for (int k = 0; k < steps; ++k) {
    mse_loss<float>(net.forward(x), y, grad);
    net.zero_grad();
    net.backward(grad, false);
    clip_grad_norm(net.params(), 1.0);
    adam.step();
  }
  std::vector<float> w;
  for (const auto& p : net.params()) w.insert(w.end(), p.data, p.data + p.size);
  return w;
}

TEST(Determinism, SameSeedGivesBitIdenticalWeightsAfterUpdates) {
  const std::vector<float> a = train(/*seed=*/5, /*steps=*/10), b = train(5, 10);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  EXPECT_NE(train(6, 10), a);
}

}  // namespace
}  // namespace flatslide::nn
