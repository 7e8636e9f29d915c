#include "raster.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace flatslide::raster {
namespace {

// First index i with centre i + 0.5 >= x, clamped to [0, limit] (0 for NaN).
int first_centre_at_or_after(double x, int limit) {
  const double i = std::ceil(x - 0.5);
  if (!(i > 0)) return 0;
  return i >= limit ? limit : static_cast<int>(i);
}

// Crossings of the horizontal line v = vc with the polygon's edges, sorted.
int row_crossings(const PixelPoint* p, int n, double vc, double* xs) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const PixelPoint a = p[i];
    const PixelPoint b = p[i + 1 == n ? 0 : i + 1];
    if ((a.v <= vc) != (b.v <= vc)) {
      xs[m++] = a.u + (vc - a.v) * (b.u - a.u) / (b.v - a.v);
    }
  }
  std::sort(xs, xs + m);
  return m;
}

template <class T>
void fill(const PixelPoint* p, int n, T value, T* image, int width, int height) {
  assert(n >= 3 && n <= kMaxVertices);
  double vmin = p[0].v, vmax = p[0].v;
  for (int i = 1; i < n; ++i) {
    vmin = std::min(vmin, p[i].v);
    vmax = std::max(vmax, p[i].v);
  }
  const int r0 = first_centre_at_or_after(vmin, height);
  const int r1 = first_centre_at_or_after(vmax, height);
  double xs[kMaxVertices];
  for (int r = r0; r < r1; ++r) {
    const int m = row_crossings(p, n, r + 0.5, xs);
    T* row = image + static_cast<size_t>(r) * width;
    for (int j = 0; j + 1 < m; j += 2) {
      const int c0 = first_centre_at_or_after(xs[j], width);
      const int c1 = first_centre_at_or_after(xs[j + 1], width);
      std::fill(row + c0, row + std::max(c0, c1), value);
    }
  }
}

}  // namespace

void fill_polygon(const PixelPoint* pts, int n, unsigned char value, unsigned char* image,
                  int width, int height) {
  fill(pts, n, value, image, width, height);
}

void fill_polygon(const PixelPoint* pts, int n, float value, float* image, int width, int height) {
  fill(pts, n, value, image, width, height);
}

}  // namespace flatslide::raster
