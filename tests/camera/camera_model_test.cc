#include "flatslide/camera_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flatslide {
namespace {

TEST(CameraModelTest, ALookingDownCameraProjectsByHand) {
  CameraModel c;  // 0.8 m above the table centre, looking down, f = 2000 px
  const cv::Point2d centre = project(c, {0, 0, 0});
  EXPECT_NEAR(centre.x, 799.5, 1e-9);
  EXPECT_NEAR(centre.y, 599.5, 1e-9);
  // Table +x is image right, table +y is image up (rows decrease).
  const cv::Point2d p = project(c, {0.03, 0.06, 0});
  EXPECT_NEAR(p.x, 799.5 + 2000 * 0.03 / 0.8, 1e-9);
  EXPECT_NEAR(p.y, 599.5 - 2000 * 0.06 / 0.8, 1e-9);
  // A point 15 mm above the table is seen farther from the centre.
  const cv::Point2d q = project(c, {0.03, 0.06, 0.015});
  EXPECT_NEAR(q.x, 799.5 + 2000 * 0.03 / 0.785, 1e-9);
}

TEST(CameraModelTest, DistortionMovesOffCentrePoints) {
  CameraModel c;
  c.distortion = {-0.2, 0, 0, 0, 0};
  const cv::Point2d p = project(c, {0.2, 0, 0});
  EXPECT_LT(p.x, 799.5 + 2000 * 0.2 / 0.8 - 1);  // barrel: pulled in
  EXPECT_NEAR(project(c, {0, 0, 0}).x, 799.5, 1e-9);
}

TEST(CameraModelTest, ValidateNamesTheBadField) {
  CameraModel c;
  EXPECT_EQ(validate_camera(c), "");
  c.fx = -1;
  EXPECT_NE(validate_camera(c).find("fx"), std::string::npos);
  c = CameraModel{};
  c.rotation = {0, 0, 0};  // looking up
  EXPECT_NE(validate_camera(c).find("look down"), std::string::npos);
  c = CameraModel{};
  c.position[2] = std::nan("");
  EXPECT_NE(validate_camera(c).find("finite"), std::string::npos);
  c = CameraModel{};
  c.cx = 5000;
  EXPECT_NE(validate_camera(c).find("principal point"), std::string::npos);
}

}  // namespace
}  // namespace flatslide
