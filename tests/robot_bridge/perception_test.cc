// Perception on images the simulated camera renders: poses back within
// millimetres, the tag's height above the table corrected, distortion
// undone, and problems reported rather than guessed.
#include "flatslide/perception.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "flatslide/image_masks.h"
#include "flatslide/sim_world.h"

namespace flatslide {
namespace {

const std::vector<TableTag> kTableTags = {
    {0, {-0.23, -0.19}, 0.05}, {1, {0.23, -0.19}, 0.05}, {2, {0.23, 0.19}, 0.05}, {3, {-0.23, 0.19}, 0.05}};

Scene three_objects() {
  Scene s;
  ObjectSpec a, b, c;
  a.shape = {ShapeKind::kRectangle, 0.08, 0.06, 0.02};
  a.pose = {0.15, 0.11, 0.4};  // far off the camera's axis: a large parallax
  a.target = true;
  b.shape = {ShapeKind::kTriangleEquilateral, 0.06, 0.06, 0.015};
  b.pose = {-0.12, -0.08, -1.2};
  c.shape = {ShapeKind::kDisc, 0.07, 0.07, 0.01};
  c.pose = {0.0, 0.0, 2.5};
  s.objects = {a, b, c};
  return s;
}

std::vector<ObjectState> states_of(const Scene& s) {
  std::vector<ObjectState> out(s.objects.size());
  for (size_t i = 0; i < out.size(); ++i) out[i].pose = s.objects[i].pose;
  return out;
}

cv::Mat render(const CameraModel& camera, const ObjectCatalogue& c, const Scene& s) {
  SimCamera sim(camera, camera_setup(c, s.table));
  return sim.render(states_of(s));
}

// The worst position (m) and yaw (rad) error of the perceived objects.
std::pair<double, double> worst_error(const PerceivedScene& seen, const Scene& truth) {
  double pos = 0, yaw = 0;
  for (size_t i = 0; i < seen.scene.objects.size(); ++i) {
    const Pose2& p = seen.scene.objects[i].pose;
    const Pose2& t = truth.objects.at(seen.tags[i] - kFirstSceneTag).pose;
    pos = std::max(pos, std::hypot(p.x - t.x, p.y - t.y));
    yaw = std::max(yaw, std::abs(std::remainder(p.yaw - t.yaw, 2 * std::numbers::pi)));
  }
  return {pos, yaw};
}

TEST(PerceptionTest, PosesComeBackWithinAMillimetreAndHalfADegree) {
  const Scene truth = three_objects();
  const ObjectCatalogue c = catalogue_for_scene(truth, kTableTags);
  const CameraModel camera;
  const Perception p = perceive(render(camera, c, truth), camera, c, truth.table, 0.002);
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_EQ(p.scene.scene.objects.size(), 3u);
  EXPECT_LT(cv::norm(p.camera_centre - camera.position), 0.01) << p.camera_centre;
  const auto [pos, yaw] = worst_error(p.scene, truth);
  EXPECT_LT(pos, 0.001);
  EXPECT_LT(yaw, 0.5 * std::numbers::pi / 180);
  EXPECT_TRUE(p.scene.scene.objects[0].target);
  std::printf("camera centre (%.4f, %.4f, %.4f) m; worst %.2f mm, %.2f deg\n", p.camera_centre[0],
              p.camera_centre[1], p.camera_centre[2], 1e3 * pos, yaw * 180 / std::numbers::pi);
}

TEST(PerceptionTest, ReadOnTheTablePlaneATallTagIsMillimetresOff) {
  const Scene truth = three_objects();
  const ObjectCatalogue c = catalogue_for_scene(truth, kTableTags);
  const CameraModel camera;
  const Perception p = perceive(render(camera, c, truth), camera, c, truth.table, 0.002);
  ASSERT_TRUE(p.ok()) << p.error();
  const std::vector<TagSighting> plane = object_sightings(p.tags, c, p.table);  // no height
  const TagSighting& far = *std::find_if(plane.begin(), plane.end(), [](const TagSighting& s) { return s.id == 10; });
  // 20 mm up, 0.187 m off the axis, 0.8 m below the camera: 4.8 mm outward.
  EXPECT_GT(std::hypot(far.pose.x - 0.15, far.pose.y - 0.11), 0.004);
}

// The ideal render seen through a lens with `camera.distortion`.
cv::Mat distort(const cv::Mat& ideal, const CameraModel& camera) {
  std::vector<cv::Point2f> pixels;
  for (int v = 0; v < ideal.rows; ++v) {
    for (int u = 0; u < ideal.cols; ++u) pixels.push_back(cv::Point2f(float(u), float(v)));
  }
  std::vector<cv::Point2f> sources;
  cv::undistortPoints(pixels, sources, camera.K(),
                      std::vector<double>(camera.distortion.begin(), camera.distortion.end()), cv::noArray(),
                      camera.K());
  cv::Mat map(ideal.size(), CV_32FC2, sources.data()), out;
  cv::remap(ideal, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(60, 60, 60));
  return out;
}

TEST(PerceptionTest, LensDistortionIsUndone) {
  const Scene truth = three_objects();
  const ObjectCatalogue c = catalogue_for_scene(truth, kTableTags);
  CameraModel lens;
  lens.distortion = {-0.12, 0.05, 0, 0, 0};
  const cv::Mat image = distort(render(CameraModel{}, c, truth), lens);
  const Perception p = perceive(image, lens, c, truth.table, 0.002);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_LT(worst_error(p.scene, truth).first, 0.0015);
  // Read as if undistorted, the same image fits worse and reads worse.
  const Perception naive = perceive(image, CameraModel{}, c, truth.table, 1.0);
  ASSERT_TRUE(naive.table.ok());
  EXPECT_GT(naive.table.rms_m, 3 * p.table.rms_m);
}

TEST(PerceptionTest, AHiddenObjectOrTooFewTableTagsIsReported) {
  Scene truth = three_objects();
  const ObjectCatalogue c = catalogue_for_scene(truth, kTableTags);
  CameraModel camera;
  SimCamera sim(camera, camera_setup(c, truth.table));
  std::vector<ObjectState> states = states_of(truth);
  states[1].fell = true;  // out of sight
  Perception p = perceive(sim.render(states), camera, c, truth.table, 0.002);
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.error().find("object 1"), std::string::npos) << p.error();
  EXPECT_NE(p.error().find("not seen"), std::string::npos) << p.error();
  // The camera moved so that two table tags leave its view.
  camera.position = {0.12, 0.0, 0.8};
  SimCamera moved(camera, camera_setup(c, truth.table));
  p = perceive(moved.render(states_of(truth)), camera, c, truth.table, 0.002);
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.error().find("table: only 2 of the table's tags seen"), std::string::npos) << p.error();
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {

TEST(ImageMasksTest, TheImagesObjectMaskMatchesTheFootprintsInAnyLight) {
  const Scene truth = three_objects();
  const ObjectCatalogue c = catalogue_for_scene(truth, kTableTags);
  const CameraModel camera;
  const cv::Mat image = render(camera, c, truth);
  const Perception p = perceive(image, camera, c, truth.table, 0.002);
  ASSERT_TRUE(p.ok()) << p.error();
  TopView view;
  view.window = WorkspaceConfig{}.camera_region;
  view.plane_z = 0.015;  // the objects' mean thickness
  const cv::Mat expected = footprint_mask(truth, states_of(truth), view);
  const cv::Mat top = top_view(image, p.table, p.camera_centre, view);
  const double clean = mask_iou(segment_objects(top, view, truth.table, c.table_tags), expected);
  EXPECT_GT(clean, 0.93);
  cv::Mat dim;
  top.convertTo(dim, -1, 0.5, 0);
  EXPECT_GT(mask_iou(segment_objects(dim, view, truth.table, c.table_tags), expected), 0.9);
  // The table's tags are not objects: without leaving them out they would be.
  EXPECT_LT(mask_iou(segment_objects(top, view, truth.table, {}), expected), clean - 0.1);
  std::printf("mask IoU %.3f\n", clean);
}

TEST(ImageMasksTest, IouOfMasks) {
  cv::Mat a(4, 4, CV_8U, cv::Scalar(0)), b(4, 4, CV_8U, cv::Scalar(0));
  EXPECT_EQ(mask_iou(a, b), 1.0);
  a(cv::Rect(0, 0, 2, 2)) = 1;
  b(cv::Rect(1, 0, 2, 2)) = 1;
  EXPECT_DOUBLE_EQ(mask_iou(a, b), 2.0 / 6.0);
  EXPECT_THROW(mask_iou(a, cv::Mat(3, 3, CV_8U)), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
