// Tags in an image to table-frame poses (tag_perception.h), on a synthetic
// camera image: tag36h11 tags drawn at known table points, seen through a
// perspective homography, detected, the table homography fitted on the
// table's tags, and each object tag's pose compared with the truth.
#include "flatslide/tag_perception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

namespace flatslide {
namespace {

// Table frame (m) -> camera pixel: a top-down 1 mm/px view of the table and
// its border, then a perspective like a camera above and behind the table.
cv::Matx33d table_to_camera() {
  const cv::Matx33d top(1000, 0, 260, 0, -1000, 220, 0, 0, 1);
  const cv::Matx33d persp(1.05, 0.08, 30, 0.02, 0.95, 25, 0.00012, 0.00025, 1);
  return persp * top;
}

cv::Point2d project(const cv::Matx33d& h, double x, double y) {
  const cv::Vec3d q = h * cv::Vec3d(x, y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

// Draws tag `id` of side `side` (m, the black square) centred at (x, y) with
// its top edge's direction at `yaw`, with a white quiet zone.
void draw_tag(cv::Mat& img, int id, double x, double y, double yaw, double side) {
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  cv::Mat marker;
  cv::aruco::drawMarker(dict, id, 80, marker, 1);
  cv::copyMakeBorder(marker, marker, 20, 20, 20, 20, cv::BORDER_CONSTANT, 255);
  const double h = side / 2 * 120.0 / 80.0;  // half side with the quiet zone
  const double c = std::cos(yaw), s = std::sin(yaw);
  // Marker image corners TL, TR, BR, BL are tag-frame (-h, h), (h, h), (h, -h), (-h, -h).
  const double tx[4] = {-h, h, h, -h}, ty[4] = {h, h, -h, -h};
  std::vector<cv::Point2f> from = {{0, 0}, {120, 0}, {120, 120}, {0, 120}}, to;
  for (int k = 0; k < 4; ++k) {
    to.push_back(cv::Point2f(project(table_to_camera(), x + c * tx[k] - s * ty[k],
                                     y + s * tx[k] + c * ty[k])));
  }
  cv::Mat warped(img.size(), CV_8UC1, cv::Scalar(0)), mask(img.size(), CV_8UC1, cv::Scalar(0));
  const cv::Mat m = cv::getPerspectiveTransform(from, to);
  cv::warpPerspective(marker, warped, m, img.size(), cv::INTER_LINEAR);
  cv::warpPerspective(cv::Mat(marker.size(), CV_8UC1, cv::Scalar(255)), mask, m, img.size(),
                      cv::INTER_NEAREST);
  warped.copyTo(img, mask);
}

ObjectCatalogue catalogue() {
  ObjectCatalogue c;
  c.table_tags = {{0, {-0.23, -0.19}}, {1, {0.23, -0.19}}, {2, {0.23, 0.19}}, {3, {-0.23, 0.19}},
                  {4, {0.0, 0.19}}};
  return c;
}

cv::Mat scene_image(bool with_tag_3) {
  cv::Mat img(560, 680, CV_8UC1, cv::Scalar(110));
  for (const TableTag& t : catalogue().table_tags) {
    if (t.id != 3 || with_tag_3) draw_tag(img, t.id, t.at.x, t.at.y, 0.0, 0.04);
  }
  draw_tag(img, 10, -0.08, 0.03, 0.6, 0.03);
  draw_tag(img, 11, 0.09, -0.06, -2.2, 0.03);
  draw_tag(img, 12, 0.02, 0.08, std::numbers::pi / 2, 0.03);
  return img;
}

TEST(TagPerceptionTest, ObjectTagPosesComeBackWithinMillimetresAndADegree) {
  const std::vector<TagCorners> seen = detect_tags(scene_image(true));
  ASSERT_EQ(seen.size(), 8u);
  const TableHomography h = fit_table_homography(seen, catalogue().table_tags, 0.003);
  ASSERT_TRUE(h.ok()) << h.error;
  EXPECT_EQ(h.tags, 5);
  const std::vector<TagSighting> s = object_sightings(seen, catalogue(), h);
  ASSERT_EQ(s.size(), 3u);
  const struct { int id; double x, y, yaw; } truth[] = {
      {10, -0.08, 0.03, 0.6}, {11, 0.09, -0.06, -2.2}, {12, 0.02, 0.08, std::numbers::pi / 2}};
  double worst_mm = 0, worst_deg = 0;
  for (const auto& t : truth) {
    bool found = false;
    for (const TagSighting& g : s) {
      if (g.id != t.id) continue;
      found = true;
      const double e = std::hypot(g.pose.x - t.x, g.pose.y - t.y);
      const double a = std::abs(std::remainder(g.pose.yaw - t.yaw, 2 * std::numbers::pi));
      worst_mm = std::max(worst_mm, 1e3 * e);
      worst_deg = std::max(worst_deg, a * 180 / std::numbers::pi);
      EXPECT_LT(e, 0.002) << "tag " << t.id;
      EXPECT_LT(std::abs(std::remainder(g.pose.yaw - t.yaw, 2 * std::numbers::pi)), 0.0175)
          << "tag " << t.id;
    }
    EXPECT_TRUE(found) << "tag " << t.id;
  }
  std::printf("homography residual %.2f mm; worst tag error %.2f mm, %.2f deg\n", 1e3 * h.rms_m,
              worst_mm, worst_deg);
}

TEST(TagPerceptionTest, TooFewTableTagsOrABadFitIsAnErrorNotAGuess) {
  std::vector<TagCorners> seen = detect_tags(scene_image(false));
  ObjectCatalogue c = catalogue();
  c.table_tags.pop_back();  // tags 0-3 only, and 3 is not in the image
  const TableHomography few = fit_table_homography(seen, c.table_tags, 0.003);
  EXPECT_FALSE(few.ok());
  EXPECT_NE(few.error.find("only 3 of the table's tags seen; at least 4"), std::string::npos)
      << few.error;
  // A table tag moved 3 cm from where the catalogue says it is.
  seen = detect_tags(scene_image(true));
  c = catalogue();
  c.table_tags[4].at.x += 0.03;
  const TableHomography off = fit_table_homography(seen, c.table_tags, 0.003);
  EXPECT_FALSE(off.ok());
  EXPECT_NE(off.error.find("residual"), std::string::npos) << off.error;
}

}  // namespace
}  // namespace flatslide
