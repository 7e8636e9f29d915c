// Image sources: a folder replays its images in name order, a wrong image
// size is refused by name.
#include "flatslide/camera_sources.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace flatslide {
namespace {

TEST(CameraSourcesTest, AFolderReplaysItsImagesInOrderThenStops) {
  const auto dir = std::filesystem::temp_directory_path() / ("flatslide_frames_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  CameraModel c;
  c.width = 32;
  c.height = 24;
  c.cx = 15.5;
  c.cy = 11.5;
  cv::imwrite((dir / "b.png").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(0, 0, 200)));
  cv::imwrite((dir / "a.png").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(200, 0, 0)));
  cv::imwrite((dir / "c.png").string(), cv::Mat(10, 10, CV_8UC3));
  FileCamera cam(dir.string(), c);
  EXPECT_EQ(cam.capture().at<cv::Vec3b>(0, 0)[0], 200);  // a.png first
  EXPECT_EQ(cam.capture().at<cv::Vec3b>(0, 0)[2], 200);
  try {
    cam.capture();
    FAIL() << "a 10x10 image was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("calibrated at 32x24"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cam.capture(), std::runtime_error);  // every image used
  std::filesystem::remove_all(dir);
  EXPECT_THROW(FileCamera((dir / "none").string(), c), std::runtime_error);
}

}  // namespace
}  // namespace flatslide
