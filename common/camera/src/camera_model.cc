#include "flatslide/camera_model.h"

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>

namespace flatslide {

cv::Matx33d CameraModel::table_from_camera() const {
  cv::Matx33d r;
  cv::Rodrigues(rotation, r);
  return r;
}

std::string validate_camera(const CameraModel& c) {
  if (c.width < 16 || c.height < 16 || c.width > 8192 || c.height > 8192) {
    return "camera width and height must be 16 to 8192 px";
  }
  const double values[] = {c.fx, c.fy, c.cx, c.cy, c.position[0], c.position[1], c.position[2],
                           c.rotation[0], c.rotation[1], c.rotation[2]};
  for (double v : values) {
    if (!std::isfinite(v)) return "camera intrinsics and pose must be finite numbers";
  }
  for (double v : c.distortion) {
    if (!std::isfinite(v)) return "camera distortion must be finite numbers";
  }
  if (c.fx <= 0 || c.fy <= 0) return "camera fx and fy must be positive";
  if (c.cx < 0 || c.cx > c.width || c.cy < 0 || c.cy > c.height) {
    return "camera principal point (cx, cy) must lie inside the image";
  }
  const cv::Matx33d r = c.table_from_camera();
  const double axis_z = r(2, 2);  // the optical axis's table z component
  if (axis_z > -0.5) return "camera must look down at the table (optical axis within 60 deg of -z)";
  if (c.position[2] <= 0) return "camera must be above the table (position z > 0)";
  return "";
}

cv::Point2d project(const CameraModel& c, const cv::Vec3d& p) {
  const cv::Matx33d camera_from_table = c.table_from_camera().t();
  const cv::Vec3d q = camera_from_table * (p - c.position);
  std::vector<cv::Point3d> in{{q[0], q[1], q[2]}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), c.K(),
                    std::vector<double>(c.distortion.begin(), c.distortion.end()), out);
  return out[0];
}

}  // namespace flatslide
