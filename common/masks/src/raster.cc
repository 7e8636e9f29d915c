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

// Integral of clamp(t, 0, 1) from 0 to t.
double ramp_integral(double t) {
  if (t <= 0) return 0;
  if (t <= 1) return 0.5 * t * t;
  return t - 0.5;
}

// One edge's piece inside one pixel row: it runs from column position xa to
// xb (clipped to [0, width]) over a signed height d. Pixel i of the row then
// gains d times the part of [i, i + 1) right of the piece, averaged over the
// piece: A_i = (R(i + 1 - x0) - R(i + 1 - x1)) / (x1 - x0). The row buffer
// holds differences A_i - A_(i-1), so a prefix sum gives the coverage.
void deposit_row(double xa, double xb, double d, double* row) {
  const double x0 = std::min(xa, xb), x1 = std::max(xa, xb);
  const int c0 = static_cast<int>(std::floor(x0));
  const int c1 = static_cast<int>(std::floor(x1)) + 1;
  double previous = 0;
  for (int i = c0; i <= c1; ++i) {
    double a = 1;
    if (x1 - x0 < 1e-12) {
      a = std::clamp(i + 1 - 0.5 * (x0 + x1), 0.0, 1.0);
    } else if (i < c1) {
      a = (ramp_integral(i + 1 - x0) - ramp_integral(i + 1 - x1)) / (x1 - x0);
    }
    row[i] += d * (a - previous);
    previous = a;
  }
}

// Deposits edge p -> q, clipped to rows [0, height) and split where it
// crosses u = 0 and u = width; the parts outside run along those borders.
void deposit_edge(PixelPoint p, PixelPoint q, int width, int height, double* acc) {
  if (p.v == q.v) return;
  double dir = 1;
  if (p.v > q.v) {
    std::swap(p, q);
    dir = -1;
  }
  const double v0 = std::max(p.v, 0.0), v1 = std::min(q.v, static_cast<double>(height));
  if (!(v0 < v1)) return;
  auto u_at = [&](double v) { return p.u + (v - p.v) * (q.u - p.u) / (q.v - p.v); };
  // v where the edge crosses u = 0 and u = width, in order along v.
  double cuts[4] = {v0, v1, v1, v1};
  int m = 1;
  if (q.u != p.u) {
    double a = p.v + (0 - p.u) * (q.v - p.v) / (q.u - p.u);
    double b = p.v + (width - p.u) * (q.v - p.v) / (q.u - p.u);
    if (a > b) std::swap(a, b);
    if (a > v0 && a < v1) cuts[m++] = a;
    if (b > v0 && b < v1) cuts[m++] = b;
  }
  cuts[m++] = v1;
  const int stride = width + 2;
  for (int k = 0; k + 1 < m; ++k) {
    const double va = cuts[k], vb = cuts[k + 1];
    for (int y = static_cast<int>(std::floor(va)); y < vb && y < height; ++y) {
      const double ya = std::max(va, static_cast<double>(y));
      const double yb = std::min(vb, y + 1.0);
      if (!(yb > ya)) continue;
      const double xa = std::clamp(u_at(ya), 0.0, static_cast<double>(width));
      const double xb = std::clamp(u_at(yb), 0.0, static_cast<double>(width));
      deposit_row(xa, xb, dir * (yb - ya), acc + static_cast<size_t>(y) * stride);
    }
  }
}

}  // namespace

void cover_polygon(const PixelPoint* pts, int n, float* image, int width, int height,
                   std::vector<double>& scratch) {
  assert(n >= 3 && n <= kMaxVertices);
  const int stride = width + 2;  // columns 0 .. width + 1: the last two take the right border
  scratch.assign(static_cast<size_t>(stride) * height, 0.0);
  double vmin = pts[0].v, vmax = pts[0].v;
  for (int i = 0; i < n; ++i) {
    deposit_edge(pts[i], pts[i + 1 == n ? 0 : i + 1], width, height, scratch.data());
    vmin = std::min(vmin, pts[i].v);
    vmax = std::max(vmax, pts[i].v);
  }
  const int r0 = std::max(0, static_cast<int>(std::floor(vmin)));
  const int r1 = std::min(height, static_cast<int>(std::ceil(vmax)));
  for (int r = r0; r < r1; ++r) {
    const double* row = scratch.data() + static_cast<size_t>(r) * stride;
    float* out = image + static_cast<size_t>(r) * width;
    double sum = 0;
    for (int c = 0; c < width; ++c) {
      sum += row[c];
      out[c] += static_cast<float>(std::min(1.0, std::abs(sum)));
    }
  }
}

void fill_polygon(const PixelPoint* pts, int n, unsigned char value, unsigned char* image,
                  int width, int height) {
  fill(pts, n, value, image, width, height);
}

void fill_polygon(const PixelPoint* pts, int n, float value, float* image, int width, int height) {
  fill(pts, n, value, image, width, height);
}

}  // namespace flatslide::raster
