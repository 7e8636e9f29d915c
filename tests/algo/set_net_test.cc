#include <gtest/gtest.h>

#include <random>

#include "flatslide/set_net.h"

namespace flatslide {
namespace {

using Mat = nn::Mat<float>;

SetNetSpec spec(bool context_max) {
  SetNetSpec s{{6, 5}, {7}, false};
  s.context_max = context_max;
  return s;
}

// Two states (3 and 2 objects); outputs queried at three columns.
struct Fixture {
  SetNet net;
  Mat x = Mat::Random(4, 5);
  std::vector<int> offsets = {0, 3, 5};
  std::vector<int> query = {0, 2, 4};
  Mat extra = Mat::Random(2, 3);
  explicit Fixture(bool context_max = false)
      : net(/*object_dim=*/4, /*extra_dim=*/2, /*out_dim=*/1, spec(context_max)) {
    net.init(3);
  }
  // Loss = sum of outputs (so dL/dy = 1).
  double loss() { return net.forward(x, offsets, query, extra).sum(); }
};

void expect_parameter_gradients(bool context_max) {
  Fixture f(context_max);
  f.net.zero_grad();
  f.loss();
  f.net.backward(Mat::Ones(1, 3));
  int checked = 0;
  for (const auto& p : f.net.params()) {
    for (int64_t i = 0; i < p.size; i += 7) {
      const float keep = p.data[i];
      const float h = 1e-2f;
      p.data[i] = keep + h;
      const double up = f.loss();
      p.data[i] = keep - h;
      const double down = f.loss();
      p.data[i] = keep;
      const double numeric = (up - down) / (2 * h);
      EXPECT_NEAR(p.grad[i], numeric, 2e-3 + 2e-2 * std::abs(numeric)) << p.name << "[" << i << "]";
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(SetNetTest, ParameterGradientsMatchFiniteDifferences) { expect_parameter_gradients(false); }

TEST(SetNetTest, ParameterGradientsMatchFiniteDifferencesWithTheMaxContext) {
  expect_parameter_gradients(true);
}

void expect_extra_gradients(bool context_max) {
  Fixture f(context_max);
  f.net.zero_grad();
  f.loss();
  const Mat d_extra = f.net.backward(Mat::Ones(1, 3));
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      const float keep = f.extra(r, c);
      f.extra(r, c) = keep + 1e-2f;
      const double up = f.loss();
      f.extra(r, c) = keep - 1e-2f;
      const double down = f.loss();
      f.extra(r, c) = keep;
      EXPECT_NEAR(d_extra(r, c), (up - down) / 2e-2, 2e-3);
    }
  }
}

TEST(SetNetTest, ExtraInputGradientMatchesFiniteDifferences) {
  expect_extra_gradients(false);
  expect_extra_gradients(true);
}

// The definition, computed by hand from the net's own encoder and head:
// head([e_k; mean_j e_j; max_{j != k} e_j; extra_k]), the max 0 for an
// object alone in its state.
TEST(SetNetTest, MaxContextIsTheMaxOverTheOtherObjects) {
  Fixture f(true);
  const std::vector<int> offsets = {0, 3, 4, 5};  // 3 objects, then two alone
  const Mat out = f.net.forward(f.x, offsets, f.query, f.extra);
  const Mat e = f.net.encoder().forward(f.x);
  const int w = static_cast<int>(e.rows());
  Mat in(3 * w + 2, 3);
  for (int q = 0; q < 3; ++q) {
    const int k = f.query[q];
    const int s = k < 3 ? 0 : k - 2;
    const int begin = offsets[s], end = offsets[s + 1];
    in.col(q).head(w) = e.col(k);
    in.col(q).segment(w, w) = e.middleCols(begin, end - begin).rowwise().mean();
    Mat others = Mat::Zero(w, 1);
    for (int j = begin; j < end; ++j) {
      if (j != k) others = others.cwiseMax(e.col(j));  // e >= 0 (ReLU)
    }
    in.col(q).segment(2 * w, w) = others;
    in.col(q).tail(2) = f.extra.col(q);
  }
  const Mat expected = f.net.head().forward(in);
  for (int q = 0; q < 3; ++q) EXPECT_NEAR(out(0, q), expected(0, q), 1e-5) << q;
}

TEST(SetNetTest, OutputOfAnObjectDependsOnItsOwnStateOnly) {
  for (const bool context_max : {false, true}) {
    Fixture f(context_max);
    const Mat before = f.net.forward(f.x, f.offsets, f.query, f.extra);
    f.x.col(4) *= 2;  // an object of the second state
    const Mat after = f.net.forward(f.x, f.offsets, f.query, f.extra);
    EXPECT_EQ(before(0, 0), after(0, 0)) << context_max;
    EXPECT_EQ(before(0, 1), after(0, 1)) << context_max;
    EXPECT_NE(before(0, 2), after(0, 2)) << context_max;
  }
}

TEST(SetNetTest, ObjectOrderWithinAStateDoesNotMatter) {
  for (const bool context_max : {false, true}) {
    Fixture f(context_max);
    const Mat before = f.net.forward(f.x, f.offsets, {0}, f.extra.leftCols(1));
    Mat swapped = f.x;
    swapped.col(1).swap(swapped.col(2));
    const Mat after = f.net.forward(swapped, f.offsets, {0}, f.extra.leftCols(1));
    EXPECT_NEAR(before(0, 0), after(0, 0), 1e-6) << context_max;
  }
}

}  // namespace
}  // namespace flatslide
