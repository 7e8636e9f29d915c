// A calibrated camera above the table: pinhole intrinsics with OpenCV's
// five-coefficient distortion, and its pose in the table frame. Frames: the
// table frame (geometry.h: origin at the table-top centre, z up, metres);
// the camera frame is OpenCV's (x right, y down, z along the optical axis).
// Pixels: OpenCV's convention, the centre of the top-left pixel at (0, 0).
#pragma once

#include <array>
#include <string>

#include <opencv2/core.hpp>


namespace flatslide {

struct CameraModel {
  int width = 1600;              // px
  int height = 1200;             // px
  double fx = 2000, fy = 2000;   // px, focal lengths
  double cx = 799.5, cy = 599.5; // px, principal point
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV)
  cv::Vec3d position{0, 0, 0.8};       // m, the camera centre in the table frame
  // rad, axis-angle of the camera frame in the table frame: (pi, 0, 0)
  // looks straight down with image x along table x.
  cv::Vec3d rotation{3.14159265358979, 0, 0};

  cv::Matx33d K() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
  cv::Matx33d table_from_camera() const;  // rotation matrix of `rotation`
};

// Empty when the model is usable, else a sentence naming the bad field.
std::string validate_camera(const CameraModel& camera);

// The pixel a table-frame point (m) projects to, distortion included.
cv::Point2d project(const CameraModel& camera, const cv::Vec3d& point_table);

}  // namespace flatslide
