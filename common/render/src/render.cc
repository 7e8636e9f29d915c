#include "flatslide/render.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "draw.h"
#include "flatslide/scenegen.h"

namespace flatslide {

namespace {

namespace rd = render_detail;

constexpr double kBaseRadius = 0.045;    // m, drawn radius of the robot base
constexpr double kGridStep = 0.05;       // m, table grid spacing
constexpr int kTitlePx = 30;             // title strip height
constexpr int kMaxSidePx = 8000;
const cv::Scalar kBackground{246, 246, 246};
const cv::Scalar kTableBorder{120, 150, 175};
const cv::Scalar kGrid{185, 212, 228};
const cv::Scalar kCamera{200, 120, 30};
const cv::Scalar kRobot{80, 80, 80};
const cv::Scalar kReach{150, 150, 150};
const cv::Scalar kPath{30, 110, 240};
const cv::Scalar kText{40, 40, 40};
const cv::Scalar kWhite{255, 255, 255};

Rect union_rect(Rect a, const Rect& b) {
  return {std::min(a.x_min, b.x_min), std::max(a.x_max, b.x_max), std::min(a.y_min, b.y_min),
          std::max(a.y_max, b.y_max)};
}

std::vector<cv::Point2d> to_pixels(const RenderView& v, const Polygon& poly) {
  std::vector<cv::Point2d> out;
  for (Vec2 p : poly) out.push_back(v.to_pixel(p));
  return out;
}

cv::Scalar darker(const cv::Scalar& c, double f) { return c * f; }

void draw_table(cv::Mat& img, const RenderView& v, const TableSpec& table) {
  const Rect r = table.rect();
  const Polygon corners = {{r.x_min, r.y_min}, {r.x_max, r.y_min}, {r.x_max, r.y_max},
                           {r.x_min, r.y_max}};
  rd::fill_polygon(img, to_pixels(v, corners), kTableColour, kTableBorder);
  // A light 5 cm grid from the table centre, for scale.
  for (double x = 0; x < r.x_max; x += kGridStep) {
    for (double sx : {x, -x}) rd::line(img, v.to_pixel({sx, r.y_min}), v.to_pixel({sx, r.y_max}), kGrid, 1);
  }
  for (double y = 0; y < r.y_max; y += kGridStep) {
    for (double sy : {y, -y}) rd::line(img, v.to_pixel({r.x_min, sy}), v.to_pixel({r.x_max, sy}), kGrid, 1);
  }
  rd::polyline(img, to_pixels(v, corners), /*closed=*/true, kTableBorder, 2);
}

void draw_graspable_edges(cv::Mat& img, const RenderView& v, const TableSpec& table) {
  const Rect r = table.rect();
  for (Edge e : kAllEdges) {
    if (!table.graspable[static_cast<int>(e)]) continue;
    Vec2 a, b;
    switch (e) {
      case Edge::kXMin: a = {r.x_min, r.y_min}; b = {r.x_min, r.y_max}; break;
      case Edge::kXMax: a = {r.x_max, r.y_min}; b = {r.x_max, r.y_max}; break;
      case Edge::kYMin: a = {r.x_min, r.y_min}; b = {r.x_max, r.y_min}; break;
      case Edge::kYMax: a = {r.x_min, r.y_max}; b = {r.x_max, r.y_max}; break;
    }
    rd::line(img, v.to_pixel(a), v.to_pixel(b), kEdgeColour, 6);
  }
}

void draw_camera_region(cv::Mat& img, const RenderView& v, const Rect& c) {
  const Vec2 k[] = {{c.x_min, c.y_min}, {c.x_max, c.y_min}, {c.x_max, c.y_max}, {c.x_min, c.y_max}};
  for (int i = 0; i < 4; ++i) {
    rd::dashed_line(img, v.to_pixel(k[i]), v.to_pixel(k[(i + 1) % 4]), kCamera, 1, 8);
  }
  rd::text(img, "camera", v.to_pixel({c.x_min, c.y_max}) + cv::Point2d(4, 14), 0.4, kCamera);
}

void draw_robot(cv::Mat& img, const RenderView& v, const WorkspaceConfig& ws) {
  const cv::Point2d base = v.to_pixel(ws.robot_base);
  rd::disc(img, base, ws.usable_reach() * v.px_per_m, kReach, 1);
  rd::disc(img, base, kBaseRadius * v.px_per_m, kRobot, -1);
  rd::disc(img, base, 0.4 * kBaseRadius * v.px_per_m, kBackground, -1);
  rd::text(img, "robot", base + cv::Point2d(1.15 * kBaseRadius * v.px_per_m, 5), 0.45, kRobot);
}

void draw_object(cv::Mat& img, const RenderView& v, const ObjectSpec& o, int index, bool fallen,
                 bool show_index) {
  const std::vector<cv::Point2d> px = to_pixels(v, world_footprint(o));
  const cv::Scalar fill = o.target ? kTargetColour : kObstacleColour;
  rd::fill_polygon(img, px, fill, darker(fill, 0.6), fallen ? 0.35 : 1.0);
  const cv::Point2d c = v.to_pixel({o.pose.x, o.pose.y});
  if (fallen) {
    const Rect b = bounding_rect(world_footprint(o));
    const double h = 0.35 * std::min(b.width(), b.height()) * v.px_per_m;
    rd::line(img, c + cv::Point2d(-h, -h), c + cv::Point2d(h, h), darker(fill, 0.6), 2);
    rd::line(img, c + cv::Point2d(-h, h), c + cv::Point2d(h, -h), darker(fill, 0.6), 2);
  }
  if (show_index) rd::label(img, std::to_string(index), c, 0.5, kWhite, darker(fill, 0.5));
}

void draw_paths(cv::Mat& img, const RenderView& v, const std::vector<PusherPath>& paths) {
  for (const PusherPath& p : paths) {
    const cv::Point2d a = v.to_pixel(p.start);
    rd::arrow(img, a, v.to_pixel(p.end), kPath, 2, 12);
    rd::disc(img, a, 4, kPath, -1);
  }
}

// Dashed outlines of every target's corridors toward the graspable edges.
void draw_corridors(cv::Mat& img, const RenderView& v, const Scene& scene) {
  for (const ObjectSpec& o : scene.objects) {
    if (!o.target) continue;
    for (Edge e : kAllEdges) {
      if (!scene.table.graspable[static_cast<int>(e)]) continue;
      const std::vector<cv::Point2d> px =
          to_pixels(v, slide_corridor(scene.table, world_footprint(o), e));
      for (size_t i = 0; i < px.size(); ++i) {
        rd::dashed_line(img, px[i], px[(i + 1) % px.size()], darker(kTargetColour, 0.8), 1, 5);
      }
    }
  }
}

// Colour key, right-aligned in the bottom margin.
void draw_legend(cv::Mat& img, const RenderView& v) {
  const struct { const char* name; cv::Scalar colour; } keys[] = {
      {"target", kTargetColour}, {"obstacle", kObstacleColour}, {"graspable edge", kEdgeColour}};
  double x = img.cols - 8.0;
  const double y = img.rows - v.margin_px * 0.4 - 2;
  for (int i = 2; i >= 0; --i) {
    int base = 0;
    const double w = cv::getTextSize(keys[i].name, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base).width;
    x -= w;
    rd::text(img, keys[i].name, {x, y + 5}, 0.45, kText, 1);
    x -= 18;
    cv::rectangle(img, cv::Rect(static_cast<int>(x), static_cast<int>(y - 6), 12, 12),
                  keys[i].colour, cv::FILLED, cv::LINE_AA);
    x -= 14;
  }
}

void draw_title(cv::Mat& img, const RenderView& v, const std::string& title) {
  if (v.title_px == 0) return;
  cv::rectangle(img, cv::Rect(0, 0, img.cols, v.title_px), cv::Scalar(255, 255, 255), cv::FILLED);
  rd::text(img, title, {8.0, v.title_px - 9.0}, 0.55, kText, 1);
  cv::line(img, {0, v.title_px - 1}, {img.cols, v.title_px - 1}, cv::Scalar(210, 210, 210), 1);
}

// A 10 cm scale bar in the bottom-left margin.
void draw_scale_bar(cv::Mat& img, const RenderView& v) {
  const cv::Point2d a(v.margin_px * 0.5, img.rows - v.margin_px * 0.4);
  const cv::Point2d b = a + cv::Point2d(0.1 * v.px_per_m, 0);
  rd::line(img, a, b, kText, 2);
  rd::line(img, a + cv::Point2d(0, -4), a + cv::Point2d(0, 4), kText, 1);
  rd::line(img, b + cv::Point2d(0, -4), b + cv::Point2d(0, 4), kText, 1);
  rd::text(img, "10 cm", b + cv::Point2d(6, 4), 0.4, kText);
}

}  // namespace

cv::Point2d RenderView::to_pixel(Vec2 p) const {
  return {margin_px + (p.x - region.x_min) * px_per_m,
          title_px + margin_px + (region.y_max - p.y) * px_per_m};
}

RenderView make_view(const Scene& scene, const RenderOptions& o) {
  if (!(o.px_per_m > 0) || o.margin_px < 0) {
    throw std::invalid_argument("render: px_per_m must be > 0 and margin_px >= 0");
  }
  RenderView v;
  v.region = scene.table.rect();
  if (o.show_camera_region) v.region = union_rect(v.region, o.workspace.camera_region);
  if (o.show_robot) {
    const Vec2 b = o.workspace.robot_base;
    const double r = kBaseRadius;
    v.region = union_rect(v.region, {b.x - r, b.x + r, b.y - r, b.y + r});
  }
  v.px_per_m = o.px_per_m;
  v.margin_px = o.margin_px;
  v.title_px = o.title.empty() ? 0 : kTitlePx;
  const double w = std::ceil(v.region.width() * o.px_per_m) + 2.0 * o.margin_px;
  const double h = std::ceil(v.region.height() * o.px_per_m) + 2.0 * o.margin_px + v.title_px;
  if (w > kMaxSidePx || h > kMaxSidePx) {
    throw std::invalid_argument("render: image larger than 8000 px a side; lower px_per_m");
  }
  v.size = cv::Size(static_cast<int>(w), static_cast<int>(h));
  return v;
}

cv::Mat render_scene(const Scene& scene, const RenderOptions& o) {
  const RenderView v = make_view(scene, o);
  cv::Mat img(v.size, CV_8UC3, kBackground);
  draw_table(img, v, scene.table);
  draw_graspable_edges(img, v, scene.table);
  if (o.show_robot) draw_robot(img, v, o.workspace);
  if (o.show_camera_region) draw_camera_region(img, v, o.workspace.camera_region);
  // Fallen objects first, so standing ones are drawn on top of them.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const bool fallen = i < o.fallen.size() && o.fallen[i];
      if (fallen == (pass == 0)) {
        draw_object(img, v, scene.objects[i], static_cast<int>(i), fallen, o.show_indices);
      }
    }
  }
  if (o.show_corridors) draw_corridors(img, v, scene);
  draw_paths(img, v, o.paths);
  draw_title(img, v, o.title);
  if (o.show_legend) draw_legend(img, v);
  draw_scale_bar(img, v);
  return img;
}

}  // namespace flatslide
