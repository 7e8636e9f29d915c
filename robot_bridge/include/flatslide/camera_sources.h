// Where the bridge's images come from (besides the simulated lab): image
// files (a recorded run replayed, or one still for a dry run) and a V4L2
// camera through OpenCV's VideoCapture. Every image must have the size the
// camera was calibrated at.
#pragma once

#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "flatslide/bridge_io.h"
#include "flatslide/camera_model.h"

namespace flatslide {

// A file: that image at every capture. A folder: its .png/.jpg files in name
// order, one per capture; past the last, capture() throws. Throws at
// construction when the path holds no image.
class FileCamera : public Camera {
 public:
  FileCamera(const std::string& path, const CameraModel& calibrated);
  cv::Mat capture() override;

 private:
  std::vector<std::string> files_;
  size_t next_ = 0;
  bool repeat_ = false;
  CameraModel calibrated_;
};

// /dev/video<index>, at the calibrated size.
class V4l2Camera : public Camera {
 public:
  V4l2Camera(int index, const CameraModel& calibrated);
  cv::Mat capture() override;

 private:
  cv::VideoCapture capture_;
  int index_;
  CameraModel calibrated_;
};

// A BGR image of the calibrated size, else std::runtime_error naming `what`.
cv::Mat checked_image(const cv::Mat& image, const CameraModel& calibrated, const std::string& what);

}  // namespace flatslide
