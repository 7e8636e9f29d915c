#include "flatslide/image_masks.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "flatslide/masks.h"
#include "flatslide/sim_camera.h"

namespace flatslide {
namespace {

// Top-view pixel (column, row) -> table point (m) on the view's plane.
cv::Matx33d view_to_table(const TopView& v) {
  const double sx = v.window.width() / v.width, sy = (v.window.y_max - v.window.y_min) / v.height;
  return {sx, 0, v.window.x_min + 0.5 * sx, 0, -sy, v.window.y_max - 0.5 * sy, 0, 0, 1};
}

cv::Vec3b median_colour(const cv::Mat& top, const cv::Mat& area) {
  std::vector<uchar> channel[3];
  for (int r = 0; r < top.rows; ++r) {
    for (int c = 0; c < top.cols; ++c) {
      if (!area.at<uchar>(r, c)) continue;
      const cv::Vec3b p = top.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) channel[k].push_back(p[k]);
    }
  }
  cv::Vec3b m(0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    if (channel[k].empty()) continue;
    std::nth_element(channel[k].begin(), channel[k].begin() + channel[k].size() / 2, channel[k].end());
    m[k] = channel[k][channel[k].size() / 2];
  }
  return m;
}

}  // namespace

cv::Mat top_view(const cv::Mat& image, const TableHomography& h, const cv::Vec3d& camera,
                 const TopView& view) {
  if (camera[2] <= view.plane_z) throw std::invalid_argument("top_view: the camera is below the plane");
  // view pixel -> plane point -> table-plane point -> image pixel
  const cv::Matx33d m = h.pixel_to_table.inv() * along_ray(camera, view.plane_z, 0) * view_to_table(view);
  cv::Mat out;
  cv::warpPerspective(image, out, cv::Mat(m), cv::Size(view.width, view.height),
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
  return out;
}

namespace {

// Fills a table-frame rectangle (m) into a top-view mask.
void fill(cv::Mat& mask, const TopView& view, const Rect& r, uchar value) {
  const double sx = view.width / view.window.width(), sy = view.height / (view.window.y_max - view.window.y_min);
  const cv::Point a(int((r.x_min - view.window.x_min) * sx), int((view.window.y_max - r.y_max) * sy));
  const cv::Point b(int((r.x_max - view.window.x_min) * sx), int((view.window.y_max - r.y_min) * sy));
  cv::rectangle(mask, a, b, cv::Scalar(value), cv::FILLED);
}

}  // namespace

cv::Mat segment_objects(const cv::Mat& top, const TopView& view, const TableSpec& table,
                        const std::vector<TableTag>& table_tags, double min_distance) {
  // The table's own area in the view (its rectangle, on the view's plane).
  cv::Mat on_table(top.size(), CV_8U, cv::Scalar(0));
  fill(on_table, view, table.rect(), 1);
  cv::Mat off_table = 1 - on_table;
  const cv::Vec3f table_colour = median_colour(top, on_table), background = median_colour(top, off_table);
  const double threshold = min_distance * cv::norm(table_colour);
  cv::Mat objects(top.size(), CV_8U);
  for (int r = 0; r < top.rows; ++r) {
    for (int c = 0; c < top.cols; ++c) {
      const cv::Vec3f p = top.at<cv::Vec3b>(r, c);
      objects.at<uchar>(r, c) = cv::norm(p - table_colour) > threshold && cv::norm(p - background) > threshold;
    }
  }
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  cv::morphologyEx(objects, objects, cv::MORPH_OPEN, kernel);
  cv::morphologyEx(objects, objects, cv::MORPH_CLOSE, kernel);
  for (const TableTag& t : table_tags) {
    const double half = (t.size > 0 ? kTagPrintMargin * t.size : 0.06) / 2 + 0.003;  // printed square and 3 mm
    fill(objects, view, {t.at.x - half, t.at.x + half, t.at.y - half, t.at.y + half}, 0);
  }
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(objects, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(objects, outlines, -1, cv::Scalar(1), cv::FILLED);
  return objects;
}

cv::Mat footprint_mask(const Scene& scene, const std::vector<ObjectState>& states, const TopView& view) {
  MaskConfig mc;
  mc.global_width = view.width;
  mc.global_height = view.height;
  WorkspaceConfig ws;
  ws.camera_region = view.window;
  MaskRenderer r(mc, ws);
  GlobalMasks m;
  r.render_global(scene, states, m);
  return m.objects;
}

double mean_top(const Scene& scene) {
  double t = 0;
  for (const ObjectSpec& o : scene.objects) t += o.shape.thickness;
  return scene.objects.empty() ? 0 : t / scene.objects.size();
}

double mask_iou(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw std::invalid_argument("mask_iou: masks of different sizes");
  const double both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  return either == 0 ? 1.0 : both / either;
}

}  // namespace flatslide
