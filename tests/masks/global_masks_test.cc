// Global masks against hand-computed pixels. The camera region is set to
// 0.64 x 0.64 m at 64 x 64 px: 1 cm a pixel, column c spans
// x in [-0.32 + 0.01 c, -0.31 + 0.01 c], row r spans y in
// [0.31 - 0.01 r, 0.32 - 0.01 r]. Default table: x in [-0.20, 0.20],
// y in [-0.16, 0.16].
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "flatslide/masks.h"

namespace flatslide {
namespace {

WorkspaceConfig centimetre_workspace() {
  WorkspaceConfig ws;
  ws.camera_region = {-0.32, 0.32, -0.32, 0.32};
  return ws;
}

MaskConfig grid64() {
  MaskConfig c;
  c.global_width = 64;
  c.global_height = 64;
  return c;
}

ObjectSpec square(double side, bool target) {
  ObjectSpec o;
  o.shape = {ShapeKind::kRectangle, side, side, 0.015};
  o.target = target;
  return o;
}

ObjectState at(double x, double y, double yaw = 0) {
  ObjectState s;
  s.pose = {x, y, yaw};
  return s;
}

// Whether the 0/1 image is set exactly on rows [r0, r1] x cols [c0, c1].
::testing::AssertionResult is_block(const cv::Mat& m, int r0, int r1, int c0, int c1) {
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const bool want = r >= r0 && r <= r1 && c >= c0 && c <= c1;
      if ((m.at<unsigned char>(r, c) == 1) != want) {
        return ::testing::AssertionFailure()
               << "pixel (" << r << ", " << c << ") is " << int(m.at<unsigned char>(r, c));
      }
    }
  }
  return ::testing::AssertionSuccess();
}

GlobalMasks render(const Scene& scene, const std::vector<ObjectState>& states) {
  MaskRenderer renderer(grid64(), centimetre_workspace());
  GlobalMasks g;
  renderer.render_global(scene, states, g);
  return g;
}

TEST(GlobalMasks, FourCentimetreSquareCoversExactlyItsSixteenPixels) {
  // x in [0.03, 0.07] -> columns 35..38; y in [0.01, 0.05] -> rows 27..30.
  Scene scene;
  scene.objects = {square(0.04, true)};
  const GlobalMasks g = render(scene, {at(0.05, 0.03)});
  EXPECT_EQ(g.objects.type(), CV_8U);
  EXPECT_EQ(g.objects.rows, 64);
  EXPECT_EQ(g.objects.cols, 64);
  EXPECT_TRUE(is_block(g.objects, 27, 30, 35, 38));
  EXPECT_TRUE(is_block(g.targets, 27, 30, 35, 38));
  EXPECT_EQ(cv::countNonZero(g.outside), 0);
}

TEST(GlobalMasks, TableMaskEndsAtTheTableEdges) {
  // x in [-0.20, 0.20] -> columns 12..51; y in [-0.16, 0.16] -> rows 16..47.
  Scene scene;
  const GlobalMasks g = render(scene, {});
  EXPECT_TRUE(is_block(g.table, 16, 47, 12, 51));
  EXPECT_EQ(cv::countNonZero(g.objects), 0);
}

TEST(GlobalMasks, TableMaskIsClippedToTheCameraRegion) {
  WorkspaceConfig ws;
  ws.camera_region = {0.0, 0.64, 0.0, 0.64};  // table covers x < 0.20, y < 0.16
  MaskRenderer renderer(grid64(), ws);
  GlobalMasks g;
  renderer.render_global(Scene{}, {}, g);
  EXPECT_TRUE(is_block(g.table, 48, 63, 0, 19));
}

TEST(GlobalMasks, OutsideMaskIsExactlyTheObjectPixelsOffTheTable) {
  // Square x in [0.18, 0.22] -> columns 50..53, y in [-0.02, 0.02] -> rows
  // 30..33; the table ends after column 51.
  Scene scene;
  scene.objects = {square(0.04, false)};
  const GlobalMasks g = render(scene, {at(0.20, 0.0)});
  EXPECT_TRUE(is_block(g.objects, 30, 33, 50, 53));
  EXPECT_TRUE(is_block(g.outside, 30, 33, 52, 53));
  EXPECT_EQ(cv::countNonZero(g.targets), 0);
  cv::Mat x;
  cv::bitwise_and(g.objects ^ g.table, g.objects, x);  // the paper's eq. 1
  EXPECT_EQ(cv::countNonZero(x != g.outside), 0);
}

TEST(GlobalMasks, FallenObjectsAreNotDrawn) {
  Scene scene;
  scene.objects = {square(0.04, true)};
  ObjectState s = at(0.05, 0.03);
  s.fell = true;
  const GlobalMasks g = render(scene, {s});
  EXPECT_EQ(cv::countNonZero(g.objects), 0);
  EXPECT_EQ(cv::countNonZero(g.targets), 0);
}

TEST(GlobalMasks, TurnedShapeCoversAboutItsArea) {
  // A 12-gon disc turned by 0.3 rad: pixel count times 1 cm^2 is within half
  // a pixel strip along the perimeter of the exact area.
  Scene scene;
  ObjectSpec disc;
  disc.shape = {ShapeKind::kDisc, 0.10, 0.10, 0.015};
  scene.objects = {disc};
  const GlobalMasks g = render(scene, {at(0.013, -0.027, 0.3)});
  const double exact = area(footprint(disc.shape));  // m^2
  const double pixels = cv::countNonZero(g.objects) * 1e-4;
  EXPECT_NEAR(pixels, exact, 0.5 * 0.01 * 0.31);
}

TEST(GlobalMasks, FloatLayoutMatchesTheImages) {
  Scene scene;
  scene.objects = {square(0.04, true), square(0.05, false)};
  const std::vector<ObjectState> states = {at(0.20, 0.0, 0.2), at(-0.1, 0.1, 1.0)};
  MaskRenderer renderer(grid64(), centimetre_workspace());
  GlobalMasks g;
  renderer.render_global(scene, states, g);
  std::vector<float> f(kGlobalChannels * 64 * 64, -1.0f);
  renderer.render_global(scene, states, f.data());
  const cv::Mat planes[kGlobalChannels] = {g.objects, g.table, g.outside, g.targets};
  for (int c = 0; c < kGlobalChannels; ++c) {
    cv::Mat as_float(64, 64, CV_32F, f.data() + c * 64 * 64);
    cv::Mat u8;
    as_float.convertTo(u8, CV_8U);
    EXPECT_EQ(cv::countNonZero(u8 != planes[c]), 0) << "channel " << c;
  }
}

TEST(GlobalMasks, ObjectsFarOutsideTheRegionAreSkippedSafely) {
  Scene scene;
  scene.objects = {square(0.04, true), square(0.04, true)};
  const GlobalMasks g = render(scene, {at(1e9, -1e9), at(0.40, 0.0)});
  EXPECT_EQ(cv::countNonZero(g.objects), 0);
}

TEST(MaskConfig, InvalidSizesAreRejected) {
  MaskConfig c;
  c.ego_size = 0;
  EXPECT_FALSE(validate(c).empty());
  EXPECT_THROW(MaskRenderer(c, WorkspaceConfig{}), std::invalid_argument);
  EXPECT_TRUE(validate(MaskConfig{}).empty());
}

TEST(GlobalMasks, MismatchedStateCountThrows) {
  Scene scene;
  scene.objects = {square(0.04, true)};
  MaskRenderer renderer(grid64(), centimetre_workspace());
  GlobalMasks g;
  EXPECT_THROW(renderer.render_global(scene, {}, g), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
