// Egocentric windows against hand-computed pixels. Window 0.30 m at 30 px:
// 1 cm a pixel; for a window centred at (cx, cy), column c spans
// x in [cx - 0.15 + 0.01 c, ...] and row r spans y down from cy + 0.15.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "ego_window.h"
#include "flatslide/masks.h"

namespace flatslide {
namespace {

using namespace ego_test;

// Whether the plane is 1 exactly on rows [r0, r1] x cols [c0, c1], else 0.
::testing::AssertionResult is_block(const float* p, int r0, int r1, int c0, int c1) {
  for (int r = 0; r < kR; ++r) {
    for (int c = 0; c < kR; ++c) {
      const bool want = r >= r0 && r <= r1 && c >= c0 && c <= c1;
      if (p[r * kR + c] != (want ? 1.0f : 0.0f)) {
        return ::testing::AssertionFailure()
               << "pixel (" << r << ", " << c << ") is " << p[r * kR + c];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(EgocentricMasks, SelfChannelIsCentred) {
  // 4 cm square at the window centre: x, y in [-0.02, 0.02] -> rows and
  // columns 13..16 of 0..29.
  Scene scene;
  scene.objects = {square(0.04, true)};
  const std::vector<float> w = window(scene, {at(0.013, -0.021)}, 0);
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kSelf), 13, 16, 13, 16));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kTargets), 13, 16, 13, 16));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kOthers), 0, -1, 0, -1));  // empty
}

TEST(EgocentricMasks, TurnedSelfIsSymmetricAboutTheWindowCentre) {
  // A centrally symmetric footprint centred in the window gives a mask
  // symmetric under the half turn, at an even resolution.
  Scene scene;
  scene.objects = {square(0.07, false)};
  MaskConfig config;
  config.ego_size = 24;
  const std::vector<float> w = window(scene, {at(0.02, 0.01, 0.4)}, 0, config);
  const float* self = channel(w, EgoChannel::kSelf, 24);
  int set = 0;
  for (int i = 0; i < 24 * 24; ++i) {
    EXPECT_EQ(self[i], self[24 * 24 - 1 - i]) << "pixel " << i;
    set += self[i] != 0;
  }
  EXPECT_GT(set, 0);
}

TEST(EgocentricMasks, NeighboursTargetsAndTableHaveTheirChannels) {
  // Object 0 at the origin; object 1 (a target) 8 cm to its right:
  // x in [0.06, 0.10] -> columns 21..24, rows 13..16. Window inside the
  // table in x and y (|x|, |y| <= 0.15): table everywhere, nothing outside.
  Scene scene;
  scene.objects = {square(0.04, false), square(0.04, true)};
  const std::vector<float> w = window(scene, {at(0.0, 0.0), at(0.08, 0.0)}, 0);
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kSelf), 13, 16, 13, 16));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kOthers), 13, 16, 21, 24));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kTargets), 13, 16, 21, 24));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kTable), 0, kR - 1, 0, kR - 1));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kOutside), 0, -1, 0, -1));
}

TEST(EgocentricMasks, OutsideChannelIsTheOverhangingPart) {
  // Object at (0.20, 0): window x in [0.05, 0.35]; the table edge x = 0.20
  // is 15 px in: table columns 0..14. Self columns 13..16, outside 15..16.
  // Window y in [-0.15, 0.15] lies inside the table's y range.
  Scene scene;
  scene.objects = {square(0.04, true)};
  const std::vector<float> w = window(scene, {at(0.20, 0.0)}, 0);
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kTable), 0, kR - 1, 0, 14));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kOutside), 13, 16, 15, 16));
}

TEST(EgocentricMasks, AxesStayTheTableAxesWhenTheObjectTurns) {
  Scene scene;
  scene.objects = {square(0.04, false), square(0.04, true)};
  const std::vector<float> straight = window(scene, {at(0.0, 0.0), at(0.08, 0.0)}, 0);
  const std::vector<float> turned = window(scene, {at(0.0, 0.0, 1.0), at(0.08, 0.0)}, 0);
  for (EgoChannel c : {EgoChannel::kOthers, EgoChannel::kTargets, EgoChannel::kTable}) {
    EXPECT_TRUE(
        std::equal(channel(straight, c), channel(straight, c) + kPlane, channel(turned, c)));
  }
}

TEST(EgocentricMasks, TranslatingObjectsTogetherLeavesTheWindowUnchanged) {
  // Four objects near the x_max edge, moved together along y by 1/128 m.
  // The object channels of every window are the same; object 0's window
  // stays inside the table's y range both times (centre y = -1/256 m and
  // +1/256 m), so its table and outside channels are the same too.
  Scene scene;
  scene.objects = {square(0.05, true), square(0.04, false), square(0.06, true)};
  ObjectSpec tri;
  tri.shape = {ShapeKind::kTriangleEquilateral, 0.06, 0.06, 0.015};
  scene.objects.push_back(tri);
  const std::vector<ObjectState> a = {at(0.1875, -0.00390625, 0.3), at(0.125, 0.0625, 1.1),
                                      at(0.09375, -0.078125, -0.4), at(0.21875, 0.03125, 2.0)};
  std::vector<ObjectState> b = a;
  for (ObjectState& s : b) s.pose.y += 0.0078125;
  for (int k = 0; k < 4; ++k) {
    const std::vector<float> wa = window(scene, a, k);
    const std::vector<float> wb = window(scene, b, k);
    for (EgoChannel c : {EgoChannel::kSelf, EgoChannel::kOthers, EgoChannel::kTargets}) {
      EXPECT_TRUE(std::equal(channel(wa, c), channel(wa, c) + kPlane, channel(wb, c)))
          << "object " << k << " channel " << static_cast<int>(c);
    }
  }
  EXPECT_EQ(window(scene, a, 0), window(scene, b, 0));
  // The window really does show the edge and an overhang.
  const std::vector<float> w0 = window(scene, a, 0);
  EXPECT_GT(std::count(channel(w0, EgoChannel::kOutside),
                       channel(w0, EgoChannel::kOutside) + kPlane, 1.0f),
            0);
}

TEST(EgocentricMasks, AllObjectsAtOnceMatchesOneAtATime) {
  Scene scene;
  scene.objects = {square(0.05, true), square(0.04, false), square(0.06, true)};
  const std::vector<ObjectState> states = {at(0.18, 0.0, 0.3), at(0.1, 0.05, 1.1),
                                           at(-0.05, -0.1, -0.4)};
  MaskRenderer renderer(centimetre_window(), WorkspaceConfig{});
  const int per = renderer.ego_floats_per_object();
  std::vector<float> all(3 * per, -1.0f);
  renderer.render_egocentric_all(scene, states, all.data());
  for (int k = 0; k < 3; ++k) {
    const std::vector<float> one = window(scene, states, k);
    EXPECT_TRUE(std::equal(one.begin(), one.end(), all.begin() + k * per)) << "object " << k;
  }
}

TEST(EgocentricMasks, FallenObjectsAreNotDrawn) {
  Scene scene;
  scene.objects = {square(0.04, false), square(0.04, true)};
  std::vector<ObjectState> states = {at(0.0, 0.0), at(0.08, 0.0)};
  states[1].fell = true;
  const std::vector<float> w = window(scene, states, 0);
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kOthers), 0, -1, 0, -1));
  EXPECT_TRUE(is_block(channel(w, EgoChannel::kTargets), 0, -1, 0, -1));
}

TEST(EgocentricMasks, ObjectIndexOutOfRangeThrows) {
  Scene scene;
  scene.objects = {square(0.04, false)};
  EXPECT_THROW(window(scene, {at(0, 0)}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
