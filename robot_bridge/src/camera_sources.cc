#include "flatslide/camera_sources.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace flatslide {

cv::Mat checked_image(const cv::Mat& image, const CameraModel& c, const std::string& what) {
  if (image.empty()) throw std::runtime_error(what + ": no image");
  if (image.cols != c.width || image.rows != c.height) {
    throw std::runtime_error(what + ": the image is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + ", the camera is calibrated at " +
                             std::to_string(c.width) + "x" + std::to_string(c.height));
  }
  if (image.type() == CV_8UC3) return image;
  cv::Mat bgr;
  if (image.type() == CV_8UC1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  }
  throw std::runtime_error(what + ": not an 8-bit colour or grey image");
}

FileCamera::FileCamera(const std::string& path, const CameraModel& calibrated) : calibrated_(calibrated) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") files_.push_back(e.path().string());
    }
    std::sort(files_.begin(), files_.end());
  } else if (fs::exists(path)) {
    files_ = {path};
    repeat_ = true;
  }
  if (files_.empty()) throw std::runtime_error("camera: no .png or .jpg image at " + path);
}

cv::Mat FileCamera::capture() {
  if (next_ >= files_.size()) {
    if (!repeat_) throw std::runtime_error("camera: every image of the folder was used");
    next_ = 0;
  }
  const std::string& f = files_[next_++];
  return checked_image(cv::imread(f, cv::IMREAD_COLOR), calibrated_, "camera: " + f);
}

V4l2Camera::V4l2Camera(int index, const CameraModel& calibrated) : index_(index), calibrated_(calibrated) {
  if (!capture_.open(index, cv::CAP_V4L2)) {
    throw std::runtime_error("camera: /dev/video" + std::to_string(index) + " does not open");
  }
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, calibrated.width);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, calibrated.height);
}

cv::Mat V4l2Camera::capture() {
  cv::Mat frame;
  // The driver queues a few frames: drop them so the image is of now.
  for (int i = 0; i < 4; ++i) capture_.grab();
  if (!capture_.retrieve(frame)) {
    throw std::runtime_error("camera: /dev/video" + std::to_string(index_) + " gave no frame");
  }
  return checked_image(frame, calibrated_, "camera: /dev/video" + std::to_string(index_));
}

}  // namespace flatslide
