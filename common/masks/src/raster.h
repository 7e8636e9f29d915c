// Exact scanline fill of polygons given in continuous pixel coordinates.
// Internal to flatslide_masks.
#pragma once

#include <cstddef>
#include <vector>

namespace flatslide::raster {

// u along columns, v along rows: pixel (row r, col c) is the unit square
// [c, c+1) x [r, r+1), its centre (c + 0.5, r + 0.5).
struct PixelPoint {
  double u = 0;
  double v = 0;
};

// Most vertices a polygon may have (bounds the per-row crossing buffer).
inline constexpr int kMaxVertices = 64;

// Sets to `value` every pixel of the row-major width x height image whose
// centre lies inside the polygon (even-odd rule; a centre exactly on a left
// edge counts as inside, on a right edge as outside). Pixels outside the
// image are skipped. Precondition: 3 <= n <= kMaxVertices.
void fill_polygon(const PixelPoint* pts, int n, unsigned char value, unsigned char* image,
                  int width, int height);
void fill_polygon(const PixelPoint* pts, int n, float value, float* image, int width, int height);

// Adds to every pixel of the row-major width x height image the fraction of
// its area the polygon covers (exact, 0 to 1; signed-area accumulation per
// row, the polygon clipped to the image). Either orientation. `scratch` is
// working memory, resized as needed. Precondition: 3 <= n <= kMaxVertices.
void cover_polygon(const PixelPoint* pts, int n, float* image, int width, int height,
                   std::vector<double>& scratch);

// Maps table-frame points (m) of a window to pixel coordinates:
// u = (x - x_min) * cols_per_m, v = (y_max - y) * rows_per_m, so row 0 is
// the window's y_max side and column 0 its x_min side.
struct PixelGrid {
  double x_min = 0;       // m
  double y_max = 0;       // m
  double cols_per_m = 1;  // 1/m
  double rows_per_m = 1;  // 1/m
  PixelPoint map(double x, double y) const {
    return {(x - x_min) * cols_per_m, (y_max - y) * rows_per_m};
  }
};

}  // namespace flatslide::raster
