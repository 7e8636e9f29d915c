#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "flatslide/masks.h"

namespace flatslide {
namespace {

TEST(SaveMasksPng, WritesGlobalAndEgocentricPictures) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "flatslide_save_masks_png_test";
  std::filesystem::remove_all(dir);
  Scene scene;
  ObjectSpec sq;
  sq.shape = {ShapeKind::kRectangle, 0.06, 0.06, 0.015};
  sq.target = true;
  scene.objects = {sq, sq};
  std::vector<ObjectState> states(2);
  states[0].pose = {0.19, 0.0, 0.3};
  states[1].pose = {0.0, 0.05, 0.0};
  MaskConfig config;  // 64 x 64 global, 24 px windows
  save_masks_png(dir.string(), scene, states, config, WorkspaceConfig{}, 0, /*ego_zoom=*/4);
  for (const char* name : {"global_objects.png", "global_table.png", "global_outside.png",
                           "global_targets.png", "global_all.png", "ego_0.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  const cv::Mat objects = cv::imread((dir / "global_objects.png").string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(objects.rows, 64);
  double hi = 0;
  cv::minMaxLoc(objects, nullptr, &hi);
  EXPECT_EQ(hi, 255.0);
  const cv::Mat ego = cv::imread((dir / "ego_0.png").string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(ego.rows, 24 * 4);
  EXPECT_EQ(ego.cols, 5 * 24 * 4 + 4 * 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flatslide
