#include "flatslide/bridge_log.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "flatslide/bridge_episode.h"
#include "flatslide/image_masks.h"

namespace flatslide {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

void draw_tags(cv::Mat& img, const Perception& p) {
  for (const TagCorners& t : p.tags) {
    std::vector<cv::Point> poly;
    for (const cv::Point2d& c : t.corners) poly.emplace_back(cv::Point(int(c.x), int(c.y)));
    cv::polylines(img, poly, true, cv::Scalar(0, 200, 0), 2);
    cv::putText(img, std::to_string(t.id), poly[0] + cv::Point(0, -6), cv::FONT_HERSHEY_SIMPLEX, 0.7,
                cv::Scalar(0, 200, 0), 2);
  }
}

void draw_path(cv::Mat& img, const Perception& p, const ToolPath& path) {
  if (!path.plan.ok) return;
  const double z = path.object_top;
  const cv::Point2d a = to_pixel(p.table, p.camera_centre, {path.plan.start.x, path.plan.start.y, z});
  const cv::Point2d b = to_pixel(p.table, p.camera_centre, {path.plan.end.x, path.plan.end.y, z});
  cv::arrowedLine(img, a, b, cv::Scalar(0, 0, 255), 4, cv::LINE_AA, 0, 0.15);
  cv::circle(img, a, 8, cv::Scalar(0, 0, 255), 3);
}

// The image's object mask | the catalogue poses' mask | both (white),
// image only (green), catalogue only (magenta).
cv::Mat mask_picture(const cv::Mat& image, const Perception& p, const std::vector<TableTag>& table_tags,
                     double* iou) {
  TopView view;
  view.window = WorkspaceConfig{}.camera_region;
  view.plane_z = mean_top(p.scene.scene);
  const cv::Mat seen = segment_objects(top_view(image, p.table, p.camera_centre, view), view, p.scene.scene.table,
                                       table_tags);
  const cv::Mat expected = footprint_mask(p.scene.scene, p.scene.states, view);
  *iou = mask_iou(seen, expected);
  cv::Mat both(seen.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  both.setTo(cv::Scalar(0, 200, 0), seen);
  both.setTo(cv::Scalar(200, 0, 200), expected);
  both.setTo(cv::Scalar(255, 255, 255), seen & expected);
  cv::Mat a, b, out;
  cv::cvtColor(seen * 255, a, cv::COLOR_GRAY2BGR);
  cv::cvtColor(expected * 255, b, cv::COLOR_GRAY2BGR);
  cv::hconcat(std::vector<cv::Mat>{a, b, both}, out);
  return out;
}

}  // namespace

BridgeLog::BridgeLog(const std::string& dir, bool pictures) : dir_(dir), pictures_(pictures) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  jsonl_.open(dir + "/steps.jsonl", std::ios::app);
  if (ec || !jsonl_) throw std::runtime_error("bridge log: cannot write to " + dir);
}

double BridgeLog::pictures(const StepRecord& r) {
  const std::string stem = dir_ + "/" + r.episode + "_step" + std::to_string(r.step);
  cv::Mat img = r.image->clone();
  draw_tags(img, *r.perception);
  if (r.path && r.perception->table.ok()) draw_path(img, *r.perception, *r.path);
  cv::putText(img, r.outcome, {20, 40}, cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(0, 0, 255), 2);
  cv::imwrite(stem + ".png", img);
  double iou = -1;
  if (r.perception->table.ok() && !r.perception->scene.scene.objects.empty()) {
    const std::vector<TableTag> none;
    const cv::Mat masks = mask_picture(*r.image, *r.perception, r.catalogue ? r.catalogue->table_tags : none, &iou);
    cv::imwrite(stem + "_masks.png", masks);
  }
  return iou;
}

void BridgeLog::step(const StepRecord& r) {
  const Perception& p = *r.perception;
  const double iou = pictures_ ? pictures(r) : -1;
  char b[512];
  std::snprintf(b, sizeof b,
                "{\"type\": \"step\", \"episode\": %s, \"step\": %d, \"tags\": %zu, \"table_rms_mm\": %.3f, "
                "\"objects\": %zu, \"perceive_ms\": %.1f, \"decide_ms\": %.1f",
                quoted(r.episode).c_str(), r.step, p.tags.size(), 1e3 * p.table.rms_m, p.scene.scene.objects.size(),
                r.perceive_ms, r.decide_ms);
  std::string line = b;
  if (r.decision && r.decision->ok) {
    std::snprintf(b, sizeof b, ", \"object\": %d, \"tag\": %d, \"distance_m\": %.4f, \"angle_rad\": %.4f",
                  r.decision->slide.object, p.scene.tags.at(r.decision->slide.object), r.decision->slide.distance,
                  r.decision->slide.angle);
    line += b;
  }
  if (r.path && r.path->plan.ok) {
    std::snprintf(b, sizeof b, ", \"drag_m\": %.4f, \"clipped\": %s", r.path->plan.distance,
                  r.path->plan.clipped ? "true" : "false");
    line += b;
  }
  line += ", \"check\": " + quoted(r.check) + ", \"outcome\": " + quoted(r.outcome);
  if (!p.ok()) line += ", \"problem\": " + quoted(p.error());
  if (iou >= 0) {
    std::snprintf(b, sizeof b, ", \"mask_iou\": %.4f", iou);
    line += b;
  }
  jsonl_ << line << "}\n" << std::flush;
}

void BridgeLog::episode(const std::string& name, const EpisodeReport& r) {
  jsonl_ << "{\"type\": \"episode\", \"episode\": " << quoted(name) << ", \"success\": " << (r.success ? "true" : "false")
         << ", \"actions\": " << r.actions << ", \"end\": " << quoted(r.end) << ", \"reason\": " << quoted(r.reason)
         << "}\n"
         << std::flush;
}

}  // namespace flatslide
