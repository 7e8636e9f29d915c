#include "flatslide/tag_perception.h"

#include <algorithm>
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

cv::Matx33d along_ray(const cv::Vec3d& c, double from_z, double to_z) {
  const double s = (c[2] - to_z) / (c[2] - from_z);
  return {s, 0, c[0] * (1 - s), 0, s, c[1] * (1 - s), 0, 0, 1};
}

cv::Point2d to_pixel(const TableHomography& h, const cv::Vec3d& c, const cv::Vec3d& p) {
  // The table-plane point on the same camera ray, then the inverse homography.
  const cv::Vec3d q = h.pixel_to_table.inv() * along_ray(c, p[2], 0) * cv::Vec3d(p[0], p[1], 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

namespace {

// The point pairs a table tag gives: its four corners in the marker's order
// (top-left first, top toward +y) where its size is known, else its centre.
void table_points(const TableTag& t, const TagCorners& s, std::vector<cv::Point2d>& pixels,
                  std::vector<cv::Point2d>& table) {
  if (t.size <= 0) {
    pixels.push_back(centre(s.corners));
    table.push_back({t.at.x, t.at.y});
    return;
  }
  const double h = t.size / 2;
  const cv::Point2d corners[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  for (int k = 0; k < 4; ++k) {
    pixels.push_back(s.corners[k]);
    table.push_back({t.at.x + corners[k].x, t.at.y + corners[k].y});
  }
}

}  // namespace

TableHomography fit_table_homography(const std::vector<TagCorners>& seen,
                                     const std::vector<TableTag>& table_tags, double max_rms_m) {
  TableHomography h;
  std::vector<cv::Point2d> pixels, table;
  for (const TableTag& t : table_tags) {
    for (const TagCorners& s : seen) {
      if (s.id != t.id) continue;
      table_points(t, s, pixels, table);
      ++h.tags;
    }
  }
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

cv::Vec3d camera_centre(const TableHomography& h, const cv::Matx33d& K) {
  // table (x, y, 1) -> pixel is K [r1 r2 t] up to scale (Zhang's method).
  const cv::Matx33d m = K.inv() * h.pixel_to_table.inv();
  cv::Vec3d r1(m(0, 0), m(1, 0), m(2, 0)), r2(m(0, 1), m(1, 1), m(2, 1)), t(m(0, 2), m(1, 2), m(2, 2));
  double scale = 2 / (cv::norm(r1) + cv::norm(r2));
  if (t[2] < 0) scale = -scale;  // the table lies in front of the camera
  r1 *= scale;
  r2 *= scale;
  t *= scale;
  const cv::Vec3d r3 = r1.cross(r2);
  const cv::Matx33d camera_from_table(r1[0], r2[0], r3[0], r1[1], r2[1], r3[1], r1[2], r2[2], r3[2]);
  return -(camera_from_table.t() * t);
}

std::vector<TagCorners> undistorted(const std::vector<TagCorners>& tags, const cv::Matx33d& K,
                                    const std::array<double, 5>& distortion) {
  std::vector<TagCorners> out = tags;
  if (std::all_of(distortion.begin(), distortion.end(), [](double k) { return k == 0; })) return out;
  std::vector<cv::Point2d> in, fixed;
  for (const TagCorners& t : tags) in.insert(in.end(), t.corners.begin(), t.corners.end());
  if (in.empty()) return out;
  cv::undistortPoints(in, fixed, K, std::vector<double>(distortion.begin(), distortion.end()),
                      cv::noArray(), K);
  for (size_t i = 0; i < out.size(); ++i) {
    for (int k = 0; k < 4; ++k) out[i].corners[k] = fixed[4 * i + k];
  }
  return out;
}

namespace {

double tag_height(const ObjectCatalogue& catalogue, int id) {
  for (const CatalogueObject& o : catalogue.objects) {
    if (o.tag == id) return o.shape.thickness;
  }
  return 0;
}

}  // namespace

std::vector<TagSighting> object_sightings(const std::vector<TagCorners>& seen,
                                          const ObjectCatalogue& catalogue,
                                          const TableHomography& h,
                                          const cv::Vec3d* camera_centre) {
  std::set<int> table_ids;
  for (const TableTag& t : catalogue.table_tags) table_ids.insert(t.id);
  std::vector<TagSighting> out;
  for (const TagCorners& s : seen) {
    if (table_ids.count(s.id)) continue;
    const double height = camera_centre ? tag_height(catalogue, s.id) : 0;
    const cv::Matx33d to_top = height > 0 ? along_ray(*camera_centre, 0, height) : cv::Matx33d::eye();
    auto read = [&](cv::Point2d pixel) {
      const Vec2 p0 = to_table(h, pixel);
      const cv::Vec3d q = to_top * cv::Vec3d(p0.x, p0.y, 1.0);
      return Vec2{q[0], q[1]};
    };
    const Vec2 c = read(centre(s.corners));
    const Vec2 left = read(s.corners[0]), right = read(s.corners[1]);
    out.push_back({s.id, {c.x, c.y, std::atan2(right.y - left.y, right.x - left.x)}});
  }
  return out;
}

}  // namespace flatslide
