#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "flatslide/render.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

Scene one_target_scene() {
  Scene s;
  ObjectSpec target;
  target.shape = {ShapeKind::kRectangle, /*size_a=*/0.08, /*size_b=*/0.06, /*thickness=*/0.015};
  target.pose = {0.05, 0.02, 0.3};
  target.target = true;
  ObjectSpec obstacle = target;
  obstacle.pose = {-0.10, -0.05, 0};
  obstacle.target = false;
  s.objects = {target, obstacle};
  return s;
}

cv::Vec3b pixel_at(const cv::Mat& img, const RenderView& v, Vec2 p, Vec2 offset = {}) {
  const cv::Point2d px = v.to_pixel(p + offset);
  return img.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x));
}

bool near_colour(cv::Vec3b px, const cv::Scalar& c) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(px[i] - c[i]) > 3) return false;
  }
  return true;
}

TEST(RenderScene, ImageHasTheSizeOfTheViewRegionAtTheScale) {
  RenderOptions o;
  o.px_per_m = 1000;
  o.margin_px = 10;
  o.show_robot = false;
  o.show_camera_region = false;
  const cv::Mat img = render_scene(Scene{}, o);
  EXPECT_EQ(img.cols, 400 + 20);
  EXPECT_EQ(img.rows, 320 + 20);
  EXPECT_EQ(img.type(), CV_8UC3);
  o.title = "title";
  EXPECT_GT(render_scene(Scene{}, o).rows, 340);
}

TEST(RenderScene, ViewIncludesTheRobotBaseAndCameraRegion) {
  const RenderOptions o;
  const RenderView v = make_view(Scene{}, o);
  EXPECT_TRUE(v.region.contains(o.workspace.robot_base));
  EXPECT_LE(v.region.x_min, o.workspace.camera_region.x_min);
  EXPECT_EQ(render_scene(Scene{}, o).size(), v.size);
}

TEST(RenderScene, TargetAndObstacleAreDrawnInTheirColours) {
  const Scene s = one_target_scene();
  RenderOptions o;
  o.show_indices = false;
  const cv::Mat img = render_scene(s, o);
  const RenderView v = make_view(s, o);
  EXPECT_TRUE(near_colour(pixel_at(img, v, {0.05, 0.02}), kTargetColour));
  EXPECT_TRUE(near_colour(pixel_at(img, v, {-0.10, -0.05}), kObstacleColour));
  EXPECT_TRUE(near_colour(pixel_at(img, v, {0.0, -0.13}, {0.012, 0.0}), kTableColour));
}

TEST(RenderScene, TargetColourSitsAtTheCentroidOfGeneratedTargets) {
  const Scene s = challenging_scene(TableSpec{}, WorkspaceConfig{}, SceneGenConfig{}, 9, 3,
                                    /*seed=*/uint64_t{5});
  RenderOptions o;
  o.show_indices = false;
  const cv::Mat img = render_scene(s, o);
  const RenderView v = make_view(s, o);
  for (const ObjectSpec& obj : s.objects) {
    const bool purple = near_colour(pixel_at(img, v, {obj.pose.x, obj.pose.y}), kTargetColour);
    EXPECT_EQ(purple, obj.target);
  }
}

TEST(RenderScene, FallenObjectsAreFaded) {
  const Scene s = one_target_scene();
  RenderOptions o;
  o.show_indices = false;
  o.fallen = {true, false};
  const cv::Mat img = render_scene(s, o);
  const RenderView v = make_view(s, o);
  EXPECT_FALSE(near_colour(pixel_at(img, v, {0.05, 0.02}, {0.01, 0.0}), kTargetColour));
  EXPECT_TRUE(near_colour(pixel_at(img, v, {-0.10, -0.05}), kObstacleColour));
}

TEST(RenderScene, GraspableEdgesAreGreen) {
  const Scene s;
  const RenderOptions o;
  const cv::Mat img = render_scene(s, o);
  const RenderView v = make_view(s, o);
  EXPECT_TRUE(near_colour(pixel_at(img, v, {s.table.size_x / 2, 0.03}), kEdgeColour));
  EXPECT_FALSE(near_colour(pixel_at(img, v, {-s.table.size_x / 2, 0.03}), kEdgeColour));
}

TEST(RenderScene, NonPositiveScaleIsRejected) {
  RenderOptions o;
  o.px_per_m = 0;
  EXPECT_THROW(render_scene(Scene{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
