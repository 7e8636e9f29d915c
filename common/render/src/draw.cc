#include "draw.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace flatslide::render_detail {

namespace {
constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kScale = 1 << kShift;

cv::Point fixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

std::vector<cv::Point> fixed(const std::vector<cv::Point2d>& pts) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const cv::Point2d& p : pts) out.push_back(fixed(p));
  return out;
}
}  // namespace

void fill_polygon(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& fill,
                  const cv::Scalar& outline, double alpha) {
  const std::vector<std::vector<cv::Point>> poly = {fixed(pts)};
  if (alpha >= 1.0) {
    cv::fillPoly(img, poly, fill, cv::LINE_AA, kShift);
  } else {
    cv::Mat layer = img.clone();
    cv::fillPoly(layer, poly, fill, cv::LINE_AA, kShift);
    cv::addWeighted(layer, alpha, img, 1.0 - alpha, 0.0, img);
  }
  cv::polylines(img, poly, /*isClosed=*/true, outline, 2, cv::LINE_AA, kShift);
}

void polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed,
              const cv::Scalar& colour, int thickness) {
  const std::vector<std::vector<cv::Point>> poly = {fixed(pts)};
  cv::polylines(img, poly, closed, colour, thickness, cv::LINE_AA, kShift);
}

void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness) {
  cv::line(img, fixed(a), fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

void dashed_line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour,
                 int thickness, double dash_px) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len <= 0) return;
  const cv::Point2d step = d * (1.0 / len);
  for (double s = 0; s < len; s += 2 * dash_px) {
    line(img, a + step * s, a + step * std::min(s + dash_px, len), colour, thickness);
  }
}

void disc(cv::Mat& img, cv::Point2d c, double radius_px, const cv::Scalar& colour,
          int thickness) {
  cv::circle(img, fixed(c), static_cast<int>(std::lround(radius_px * kScale)), colour, thickness,
             cv::LINE_AA, kShift);
}

void arrow(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour,
           int thickness, double head_px) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len <= 0) return;
  cv::arrowedLine(img, fixed(a), fixed(b), colour, thickness, cv::LINE_AA, kShift,
                  std::min(0.5, head_px / len));
}

void label(cv::Mat& img, const std::string& s, cv::Point2d c, double scale,
           const cv::Scalar& colour, const cv::Scalar& halo) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 2, &baseline);
  const cv::Point origin(static_cast<int>(std::lround(c.x - size.width / 2.0)),
                         static_cast<int>(std::lround(c.y + size.height / 2.0)));
  cv::putText(img, s, origin, cv::FONT_HERSHEY_SIMPLEX, scale, halo, 4, cv::LINE_AA);
  cv::putText(img, s, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 2, cv::LINE_AA);
}

void text(cv::Mat& img, const std::string& s, cv::Point2d origin, double scale,
          const cv::Scalar& colour, int thickness) {
  const cv::Point o(static_cast<int>(std::lround(origin.x)), static_cast<int>(std::lround(origin.y)));
  cv::putText(img, s, o, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace flatslide::render_detail
