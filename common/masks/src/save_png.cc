#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "flatslide/masks.h"

namespace flatslide {
namespace {

constexpr int kGap = 2;  // px of grey between tiles
constexpr unsigned char kGrey = 128;

void write(const std::filesystem::path& file, const cv::Mat& image) {
  if (!cv::imwrite(file.string(), image)) {
    throw std::runtime_error("save_masks_png: cannot write " + file.string());
  }
}

// Side-by-side tiles with grey gaps; every tile is 0/1 CV_8U of one size.
cv::Mat tiled(const std::vector<cv::Mat>& tiles, int zoom) {
  const int w = tiles[0].cols * zoom;
  const int h = tiles[0].rows * zoom;
  const int n = static_cast<int>(tiles.size());
  cv::Mat out(h, n * w + (n - 1) * kGap, CV_8U, cv::Scalar(kGrey));
  for (int i = 0; i < n; ++i) {
    cv::Mat big;
    cv::resize(tiles[i] * 255, big, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    big.copyTo(out(cv::Rect(i * (w + kGap), 0, w, h)));
  }
  return out;
}

}  // namespace

void save_masks_png(const std::string& dir, const Scene& scene,
                    const std::vector<ObjectState>& states, const MaskConfig& config,
                    const WorkspaceConfig& workspace, int k, int ego_zoom) {
  const std::filesystem::path root(dir);
  std::filesystem::create_directories(root);
  MaskRenderer renderer(config, workspace);
  GlobalMasks g;
  renderer.render_global(scene, states, g);
  const std::vector<cv::Mat> globals = {g.objects, g.table, g.outside, g.targets};
  const char* names[] = {"global_objects.png", "global_table.png", "global_outside.png",
                         "global_targets.png"};
  for (int c = 0; c < kGlobalChannels; ++c) write(root / names[c], globals[c] * 255);
  write(root / "global_all.png", tiled(globals, /*zoom=*/4));

  std::vector<float> ego(static_cast<size_t>(renderer.ego_floats_per_object()));
  renderer.render_egocentric(scene, states, k, ego.data());
  const int r = config.ego_size;
  std::vector<cv::Mat> channels;
  for (int c = 0; c < kEgoChannels; ++c) {
    cv::Mat plane(r, r, CV_32F, ego.data() + static_cast<size_t>(c) * r * r);
    cv::Mat u8;
    plane.convertTo(u8, CV_8U);
    channels.push_back(u8);
  }
  write(root / ("ego_" + std::to_string(k) + ".png"), tiled(channels, ego_zoom));
}

}  // namespace flatslide
