// masks_bench: timings of the observation code for a 9-object scene.
//
// Usage: masks_bench [--png DIR]   (DIR: also write the pictures there)
// Prints one line per figure, then one JSON object with all of them
// (microseconds per call, best of 5 repeats of a timed loop).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "flatslide/cli.h"
#include "flatslide/masks.h"

namespace flatslide {
namespace {

// 9 objects, 3 targets, some over the x_max / y_max edges (default table).
void bench_scene(Scene& scene, std::vector<ObjectState>& states) {
  const ShapeKind kinds[9] = {ShapeKind::kRectangle,     ShapeKind::kDisc,
                              ShapeKind::kTriangleRight, ShapeKind::kHexagon,
                              ShapeKind::kTrapezoid,     ShapeKind::kTriangleEquilateral,
                              ShapeKind::kRectangle,     ShapeKind::kTriangleIsosceles,
                              ShapeKind::kDisc};
  const Pose2 poses[9] = {{0.17, 0.0, 0.2},    {0.05, 0.05, 0},   {-0.1, 0.1, 1.0},
                          {-0.05, -0.08, 0.3}, {0.1, -0.1, -0.5}, {0.0, 0.14, 0.7},
                          {-0.15, -0.02, 0.1}, {0.12, 0.09, 2.0}, {-0.02, -0.01, 0}};
  for (int i = 0; i < 9; ++i) {
    ObjectSpec o;
    o.shape = {kinds[i], 0.06, 0.05, 0.015};
    o.target = i % 3 == 0;
    scene.objects.push_back(o);
    ObjectState s;
    s.pose = poses[i];
    states.push_back(s);
  }
}

// Best-of-5 mean microseconds of `fn` over `iters` calls.
template <class Fn>
double time_us(int iters, Fn&& fn) {
  double best = 1e30;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < iters; ++i) fn();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count() / iters);
  }
  return best;
}

// Reference: I_o, I_t, I_x with cv::fillConvexPoly (8 bits of sub-pixel
// shift), as the notes measured it. OpenCV's rule marks every pixel the
// rounded outline touches, so its masks are about half a pixel fatter.
void opencv_global(const Scene& scene, const std::vector<ObjectState>& states,
                   const WorkspaceConfig& ws, int size, cv::Mat* masks) {
  const Rect& reg = ws.camera_region;
  const double su = 256.0 * size / reg.width(), sv = 256.0 * size / reg.height();
  auto map = [&](Vec2 p) {
    // OpenCV puts pixel centres on integers: half a pixel (128/256) less.
    return cv::Point(static_cast<int>(std::lround((p.x - reg.x_min) * su - 128)),
                     static_cast<int>(std::lround((reg.y_max - p.y) * sv - 128)));
  };
  for (int c = 0; c < 3; ++c) {
    masks[c].create(size, size, CV_8U);
    masks[c].setTo(0);
  }
  std::vector<cv::Point> pts;
  for (size_t j = 0; j < states.size(); ++j) {
    pts.clear();
    for (const Vec2& p : world_footprint(scene.objects[j].shape, states[j].pose)) {
      pts.push_back(map(p));
    }
    cv::fillConvexPoly(masks[0], pts, 1, cv::LINE_8, 8);
  }
  const Rect t = scene.table.rect();
  const std::vector<cv::Point> table = {map({t.x_min, t.y_min}), map({t.x_max, t.y_min}),
                                        map({t.x_max, t.y_max}), map({t.x_min, t.y_max})};
  cv::fillConvexPoly(masks[1], table, 1, cv::LINE_8, 8);
  cv::bitwise_and(masks[0], 1 - masks[1], masks[2]);
}

int run(const std::string& png_dir) {
  Scene scene;
  std::vector<ObjectState> states;
  bench_scene(scene, states);
  const WorkspaceConfig ws;
  std::vector<std::pair<std::string, double>> figures;

  MaskRenderer r64(MaskConfig{}, ws);
  GlobalMasks g;
  figures.push_back({"global_us_64", time_us(20000, [&] { r64.render_global(scene, states, g); })});
  std::vector<float> gf(kGlobalChannels * 64 * 64);
  figures.push_back(
      {"global_float_us_64", time_us(20000, [&] { r64.render_global(scene, states, gf.data()); })});
  cv::Mat cvm[3];
  figures.push_back(
      {"global_opencv_us_64", time_us(20000, [&] { opencv_global(scene, states, ws, 64, cvm); })});
  for (bool coverage : {false, true}) {
    for (int px : {8, 16, 24, 32}) {
      MaskConfig mc;
      mc.ego_size = px;
      mc.ego_coverage = coverage;
      MaskRenderer r(mc, ws);
      std::vector<float> ego(9 * r.ego_floats_per_object());
      figures.push_back({std::string(coverage ? "ego_coverage_us_n9_r" : "ego_us_n9_r") +
                             std::to_string(px),
                         time_us(5000, [&] { r.render_egocentric_all(scene, states, ego.data()); })});
    }
  }
  const TaskStatus status = evaluate_task(scene, states, ws, TaskConfig{});
  std::vector<float> feats(9 * kObjectFeatureSize);
  figures.push_back({"features_us_n9", time_us(20000, [&] {
                       r64.write_features(scene, states, status, feats.data());
                     })});
  TaskStatus sink;
  figures.push_back({"task_us_n9", time_us(20000, [&] {
                       sink = evaluate_task(scene, states, ws, TaskConfig{});
                     })});

  for (const auto& [name, us] : figures) std::printf("%-22s %9.3f us\n", name.c_str(), us);
  std::printf("{");
  for (size_t i = 0; i < figures.size(); ++i) {
    std::printf("%s\"%s\":%.3f", i ? "," : "", figures[i].first.c_str(), figures[i].second);
  }
  std::printf("}\n");
  if (!png_dir.empty()) save_masks_png(png_dir, scene, states, MaskConfig{}, ws, /*k=*/0);
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  std::string png_dir;
  flatslide::cli::Parser p(
      "masks_bench",
      "Times global masks (64x64), egocentric masks of 9 objects (8/16/24/32 px;\n"
      "centre-inside pixels, then area coverage), feature vectors and the task\n"
      "judgement; last line is JSON (microseconds).");
  p.option("--png", png_dir, "DIR", "also write the bench scene's masks as PNG images there");
  return flatslide::cli::run_main(p, argc, argv, [&] { return flatslide::run(png_dir); });
}
