#include "flatslide/tag_perception.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace flatslide {

namespace {

// The diagonals' intersection of a quadrilateral (the tag's centre under
// perspective).
cv::Point2d centre(const std::array<cv::Point2d, 4>& c) {
  const cv::Point2d d1 = c[2] - c[0], d2 = c[3] - c[1], r = c[1] - c[0];
  const double den = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(den) < 1e-12) return (c[0] + c[1] + c[2] + c[3]) * 0.25;
  const double t = (r.x * d2.y - r.y * d2.x) / den;
  return c[0] + t * d1;
}

}  // namespace

std::vector<TagCorners> detect_tags(const cv::Mat& image) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
  // A tag with a one-cell white margin on a darker surface also gives the
  // margin's outline as a candidate; at the default 0.05 of the perimeter it
  // is too close to the tag's own square, which is then dropped.
  params->minMarkerDistanceRate = 0.02;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dict, corners, ids, params);
  std::vector<TagCorners> out(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    out[i].id = ids[i];
    for (int k = 0; k < 4; ++k) out[i].corners[k] = corners[i][k];
  }
  return out;
}

Vec2 to_table(const TableHomography& h, cv::Point2d p) {
  const cv::Vec3d q = h.pixel_to_table * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

TableHomography fit_table_homography(const std::vector<TagCorners>& seen,
                                     const std::vector<TableTag>& table_tags, double max_rms_m) {
  TableHomography h;
  std::vector<cv::Point2d> pixels, table;
  for (const TableTag& t : table_tags) {
    for (const TagCorners& s : seen) {
      if (s.id != t.id) continue;
      pixels.push_back(centre(s.corners));
      table.push_back({t.at.x, t.at.y});
    }
  }
  h.tags = static_cast<int>(pixels.size());
  if (h.tags < 4) {
    h.error = "only " + std::to_string(h.tags) + " of the table's tags seen; at least 4 are needed";
    return h;
  }
  const cv::Mat H = cv::findHomography(pixels, table, 0);
  if (H.empty()) {
    h.error = "the table tags give no homography (degenerate layout)";
    return h;
  }
  h.pixel_to_table = cv::Matx33d(H);
  double sum = 0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Vec2 p = to_table(h, pixels[i]);
    sum += (p.x - table[i].x) * (p.x - table[i].x) + (p.y - table[i].y) * (p.y - table[i].y);
  }
  h.rms_m = std::sqrt(sum / pixels.size());
  if (h.rms_m > max_rms_m) {
    char why[128];
    std::snprintf(why, sizeof why, "the homography's residual %.4f m exceeds %.4f m", h.rms_m,
                  max_rms_m);
    h.error = why;
  }
  return h;
}

std::vector<TagSighting> object_sightings(const std::vector<TagCorners>& seen,
                                          const ObjectCatalogue& catalogue,
                                          const TableHomography& h) {
  std::set<int> table_ids;
  for (const TableTag& t : catalogue.table_tags) table_ids.insert(t.id);
  std::vector<TagSighting> out;
  for (const TagCorners& s : seen) {
    if (table_ids.count(s.id)) continue;
    const Vec2 c = to_table(h, centre(s.corners));
    const Vec2 left = to_table(h, s.corners[0]), right = to_table(h, s.corners[1]);
    out.push_back({s.id, {c.x, c.y, std::atan2(right.y - left.y, right.x - left.x)}});
  }
  return out;
}

}  // namespace flatslide
