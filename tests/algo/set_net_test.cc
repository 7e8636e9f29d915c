#include <gtest/gtest.h>

#include <random>

#include "flatslide/set_net.h"

namespace flatslide {
namespace {

using Mat = nn::Mat<float>;

// Two states (3 and 2 objects); outputs queried at three columns.
struct Fixture {
  SetNet net{/*object_dim=*/4, /*extra_dim=*/2, /*out_dim=*/1, SetNetSpec{{6, 5}, {7}, false}};
  Mat x = Mat::Random(4, 5);
  std::vector<int> offsets = {0, 3, 5};
  std::vector<int> query = {0, 2, 4};
  Mat extra = Mat::Random(2, 3);
  Fixture() { net.init(3); }
  // Loss = sum of outputs (so dL/dy = 1).
  double loss() { return net.forward(x, offsets, query, extra).sum(); }
};

TEST(SetNetTest, ParameterGradientsMatchFiniteDifferences) {
  Fixture f;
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

TEST(SetNetTest, ExtraInputGradientMatchesFiniteDifferences) {
  Fixture f;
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

TEST(SetNetTest, OutputOfAnObjectDependsOnItsOwnStateOnly) {
  Fixture f;
  const Mat before = f.net.forward(f.x, f.offsets, f.query, f.extra);
  f.x.col(4) *= 2;  // an object of the second state
  const Mat after = f.net.forward(f.x, f.offsets, f.query, f.extra);
  EXPECT_EQ(before(0, 0), after(0, 0));
  EXPECT_EQ(before(0, 1), after(0, 1));
  EXPECT_NE(before(0, 2), after(0, 2));
}

TEST(SetNetTest, ObjectOrderWithinAStateDoesNotMatter) {
  Fixture f;
  const Mat before = f.net.forward(f.x, f.offsets, {0}, f.extra.leftCols(1));
  Mat swapped = f.x;
  swapped.col(1).swap(swapped.col(2));
  const Mat after = f.net.forward(swapped, f.offsets, {0}, f.extra.leftCols(1));
  EXPECT_NEAR(before(0, 0), after(0, 0), 1e-6);
}

}  // namespace
}  // namespace flatslide
