// Forward results, shapes, buffer reuse and the Sequential contract.
#include "flatslide/nn/layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "flatslide/nn/conv2d.h"
#include "flatslide/nn/sequential.h"

namespace flatslide::nn {
namespace {

using MatF = Mat<float>;

TEST(Layers, LinearComputesWeightTimesInputPlusBias) {
  Linear<float> lin(3, 2);
  std::vector<ParamView<float>> ps;
  lin.params("", ps);
  const float w[] = {1, 2, 3, 4, 5, 6};  // row-major {2, 3}
  std::copy(w, w + 6, ps[0].data);
  ps[1].data[0] = 0.5f, ps[1].data[1] = -1.f;
  MatF x(3, 2);
  x << 1, 0, 1, 1, 1, 2;
  const MatF y = lin.forward(x);
  EXPECT_FLOAT_EQ(y(0, 0), 1 + 2 + 3 + 0.5f);
  EXPECT_FLOAT_EQ(y(1, 0), 4 + 5 + 6 - 1.f);
  EXPECT_FLOAT_EQ(y(0, 1), 0 + 2 + 6 + 0.5f);
  EXPECT_FLOAT_EQ(y(1, 1), 0 + 5 + 12 - 1.f);
}

TEST(Layers, LayerNormGivesZeroMeanUnitVariancePerSample) {
  LayerNorm<float> ln(16);
  std::mt19937_64 rng(1);
  std::normal_distribution<float> n(3.f, 5.f);
  MatF x(16, 4);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  const MatF y = ln.forward(x);
  for (Eigen::Index j = 0; j < 4; ++j) {
    EXPECT_NEAR(y.col(j).mean(), 0.f, 1e-5);
    EXPECT_NEAR(y.col(j).squaredNorm() / 16, 1.f, 1e-3);
  }
}

// Direct (naive) convolution, the reference for the im2col path.
float direct_conv(const Conv2d<float>& conv, const std::vector<ParamView<float>>& ps, const MatF& x,
                  int b, int oc, int oy, int ox) {
  const Conv2dShape& s = conv.shape();
  float acc = ps[1].data[oc];
  for (int c = 0; c < s.in_channels; ++c) {
    for (int ky = 0; ky < s.kernel; ++ky) {
      for (int kx = 0; kx < s.kernel; ++kx) {
        const int iy = oy * s.stride - s.pad + ky, ix = ox * s.stride - s.pad + kx;
        if (iy < 0 || iy >= s.height || ix < 0 || ix >= s.width) continue;
        const float w = ps[0].data[((oc * s.in_channels + c) * s.kernel + ky) * s.kernel + kx];
        acc += w * x(c * s.height * s.width + iy * s.width + ix, b);
      }
    }
  }
  return acc;
}

TEST(Layers, Conv2dMatchesADirectConvolution) {
  Conv2d<float> conv({.in_channels = 3,
                      .height = 16,
                      .width = 16,
                      .out_channels = 4,
                      .kernel = 3,
                      .stride = 2,
                      .pad = 1});
  std::mt19937_64 rng(2);
  conv.init(rng);
  std::vector<ParamView<float>> ps;
  conv.params("", ps);
  const MatF x = MatF::Random(conv.in_dim(), 3);
  const MatF y = conv.forward(x);
  const int oh = conv.shape().out_height(), ow = conv.shape().out_width();
  ASSERT_EQ(oh, 8);
  ASSERT_EQ(y.rows(), 4 * 8 * 8);
  for (int b = 0; b < 3; ++b) {
    for (int oc = 0; oc < 4; ++oc) {
      for (int p = 0; p < oh * ow; ++p) {
        EXPECT_NEAR(y(oc * oh * ow + p, b), direct_conv(conv, ps, x, b, oc, p / ow, p % ow), 1e-5);
      }
    }
  }
}

TEST(Layers, Conv2dRejectsAKernelLargerThanThePaddedImage) {
  EXPECT_THROW(Conv2d<float>({.in_channels = 1,
                              .height = 2,
                              .width = 2,
                              .out_channels = 1,
                              .kernel = 5,
                              .stride = 1,
                              .pad = 0}),
               std::invalid_argument);
}

TEST(Sequential, DescribesItsLayersAsTheArchitectureId) {
  Sequential<float> net =
      make_mlp<float>({.in = 4, .hidden = {8}, .out = 2, .layer_norm = true, .tanh_output = true});
  EXPECT_EQ(net.describe(), "Linear(4,8);LayerNorm(8);ReLU(8);Linear(8,2);Tanh(2)");
  EXPECT_EQ(net.num_params(), 4 * 8 + 8 + 8 + 8 + 8 * 2 + 2);
  EXPECT_EQ(net.params()[0].name, "0.weight");
  EXPECT_EQ(net.params()[2].name, "1.weight");
}

TEST(Sequential, RejectsALayerWhoseInputDoesNotFitThePreviousOutput) {
  Sequential<float> net;
  net.emplace<Linear<float>>(4, 8);
  EXPECT_THROW(net.emplace<Linear<float>>(7, 2), std::invalid_argument);
}

TEST(Sequential, RejectsInputAndGradientsOfTheWrongShape) {
  Sequential<float> net = make_mlp<float>({.in = 4, .hidden = {8}, .out = 2});
  const MatF wrong_rows = MatF::Zero(5, 3), x = MatF::Zero(4, 3), wrong_cols = MatF::Zero(2, 4);
  EXPECT_THROW(net.forward(wrong_rows), std::invalid_argument);
  net.forward(x);
  EXPECT_THROW(net.backward(wrong_cols), std::invalid_argument);
}

TEST(Sequential, ReusesItsBuffersForTheSameOrASmallerBatch) {
  Sequential<float> net = make_mlp<float>({.in = 4, .hidden = {8}, .out = 2});
  net.init(1);
  // Inputs must outlive backward (layer.h), so they are named.
  const MatF x16 = MatF::Ones(4, 16), dy16 = MatF::Ones(2, 16);
  const MatF x9 = MatF::Ones(4, 9), dy9 = MatF::Ones(2, 9);
  const float* out = net.forward(x16).data();
  const float* grad = net.backward(dy16).data();
  EXPECT_EQ(net.forward(x16).data(), out);
  EXPECT_EQ(net.backward(dy16).data(), grad);
  EXPECT_EQ(net.forward(x9).data(), out);
  EXPECT_EQ(net.backward(dy9).data(), grad);
}

TEST(Sequential, SkipsTheInputGradientWhenNotNeeded) {
  Sequential<float> net = make_mlp<float>({.in = 4, .hidden = {8}, .out = 2});
  net.init(1);
  const MatF x = MatF::Ones(4, 3), dy = MatF::Ones(2, 3);
  net.forward(x);
  EXPECT_EQ(net.backward(dy, /*need_dx=*/false).size(), 0);
}

}  // namespace
}  // namespace flatslide::nn
