// Internal to flatslide_render: anti-aliased OpenCV drawing helpers working
// in sub-pixel coordinates (cv::Point2d pixels, x right, y down).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace flatslide::render_detail {

// Filled polygon with an outline; `alpha` < 1 blends it over the image.
void fill_polygon(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& fill,
                  const cv::Scalar& outline, double alpha = 1.0);
void polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, bool closed,
              const cv::Scalar& colour, int thickness);
void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness);
void dashed_line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour,
                 int thickness, double dash_px);
void disc(cv::Mat& img, cv::Point2d c, double radius_px, const cv::Scalar& colour,
          int thickness);  // thickness < 0 fills
// Arrow from a to b with a head of `head_px` pixels.
void arrow(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour,
           int thickness, double head_px);
// Text centred on `c`, with a contrasting halo for legibility.
void label(cv::Mat& img, const std::string& text, cv::Point2d c, double scale,
           const cv::Scalar& colour, const cv::Scalar& halo);
// Text with its baseline-left corner at `origin`.
void text(cv::Mat& img, const std::string& text, cv::Point2d origin, double scale,
          const cv::Scalar& colour, int thickness = 1);

}  // namespace flatslide::render_detail
