#include "flatslide/sim_camera.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>

namespace flatslide {
namespace {

struct Seen {
  int id;
  cv::Point2d centre;
  double yaw;  // rad, table frame, of the tag's top edge (corner 0 -> 1)
};

std::vector<Seen> detect(const cv::Mat& image) {
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
  // A tag with a one-cell white margin on a darker surface also gives the
  // margin's outline as a candidate; at the default 0.05 of the perimeter it
  // is too close to the tag's own square, which is then dropped.
  params->minMarkerDistanceRate = 0.02;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, dict, corners, ids, params);
  std::vector<Seen> out;
  for (size_t i = 0; i < ids.size(); ++i) {
    const auto& c = corners[i];
    const cv::Point2d centre = (c[0] + c[1] + c[2] + c[3]) * 0.25;
    // Image y runs against table y for a camera looking down.
    out.push_back({ids[i], centre, std::atan2(-(c[1].y - c[0].y), c[1].x - c[0].x)});
  }
  return out;
}

const Seen* find(const std::vector<Seen>& seen, int id) {
  for (const Seen& s : seen) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

SimCameraSetup two_objects() {
  SimCameraSetup s;
  ObjectSpec book;
  book.shape = {ShapeKind::kRectangle, 0.08, 0.06, 0.015};
  ObjectSpec plate;
  plate.shape = {ShapeKind::kDisc, 0.07, 0.07, 0.012};
  s.scene.objects = {book, plate};
  s.object_tags = {{10, 0.03, {}}, {11, 0.025, {}}};
  s.table_tags = {{0, 0.05, {-0.23, -0.19}}, {1, 0.05, {0.23, -0.19}}, {2, 0.05, {0.23, 0.19}},
                  {3, 0.05, {-0.23, 0.19}}};
  return s;
}

TEST(SimCameraTest, TagsAppearWhereTheCameraModelProjectsThemUpright) {
  const CameraModel camera;
  SimCamera sim(camera, two_objects());
  std::vector<ObjectState> states(2);
  states[0].pose = {0.05, -0.04, 0.6};
  states[1].pose = {-0.09, 0.07, -2.0};
  const cv::Mat image = sim.render(states);
  ASSERT_EQ(image.cols, camera.width);
  ASSERT_EQ(image.rows, camera.height);
  const std::vector<Seen> seen = detect(image);
  for (int id = 0; id < 4; ++id) {
    const Seen* s = find(seen, id);
    ASSERT_NE(s, nullptr) << "table tag " << id;
    const TableTagPrint& t = two_objects().table_tags[id];
    const cv::Point2d p = project(camera, {t.at.x, t.at.y, 0});
    EXPECT_NEAR(s->centre.x, p.x, 1.0) << id;
    EXPECT_NEAR(s->centre.y, p.y, 1.0) << id;
    EXPECT_NEAR(s->yaw, 0.0, 0.02) << id;
  }
  const double heights[] = {0.015, 0.012};
  for (int i = 0; i < 2; ++i) {
    const Seen* s = find(seen, 10 + i);
    ASSERT_NE(s, nullptr) << "object tag " << 10 + i;
    const cv::Point2d p = project(camera, {states[i].pose.x, states[i].pose.y, heights[i]});
    EXPECT_NEAR(s->centre.x, p.x, 1.0) << i;
    EXPECT_NEAR(s->centre.y, p.y, 1.0) << i;
    EXPECT_NEAR(std::remainder(s->yaw - states[i].pose.yaw, 2 * M_PI), 0.0, 0.02) << i;
  }
}

TEST(SimCameraTest, AFallenObjectIsNotDrawn) {
  SimCamera sim(CameraModel{}, two_objects());
  std::vector<ObjectState> states(2);
  states[1].pose = {-0.09, 0.07, 0};
  states[0].fell = true;
  const std::vector<Seen> seen = detect(sim.render(states));
  EXPECT_EQ(find(seen, 10), nullptr);
  EXPECT_NE(find(seen, 11), nullptr);
}

TEST(SimCameraTest, ACameraMuJoCoCannotRenderIsRefused) {
  CameraModel c;
  c.distortion[0] = 0.1;
  try {
    SimCamera sim(c, two_objects());
    FAIL() << "a distorted camera was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("distortion"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SimCamera(CameraModel{}, two_objects()).render(std::vector<ObjectState>(1)),
               std::invalid_argument);
}

TEST(SimCameraTest, FittingTagSizeStaysInsideTheFootprint) {
  // Equilateral side 4 cm: inradius 11.5 mm, minus 1 mm, times sqrt(2) / 1.25.
  const double s = fitting_tag_size({ShapeKind::kTriangleEquilateral, 0.04, 0.04, 0.01}, 0.03, 0.001);
  EXPECT_NEAR(s, (0.04 / (2 * std::sqrt(3.0)) - 0.001) * std::sqrt(2.0) / 1.25, 1e-9);
  EXPECT_DOUBLE_EQ(fitting_tag_size({ShapeKind::kRectangle, 0.12, 0.12, 0.01}, 0.03, 0.001), 0.03);
}

}  // namespace
}  // namespace flatslide
