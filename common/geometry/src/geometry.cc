#include "flatslide/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flatslide {

double norm(Vec2 a) { return std::hypot(a.x, a.y); }

Vec2 apply(const Pose2& pose, Vec2 p) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

double signed_area(const Polygon& poly) {
  double twice = 0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    twice += cross(poly[i], poly[(i + 1) % n]);
  }
  return 0.5 * twice;
}

double area(const Polygon& poly) { return std::abs(signed_area(poly)); }

Vec2 centroid(const Polygon& poly) {
  double a2 = 0;
  Vec2 acc;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2 p = poly[i];
    const Vec2 q = poly[(i + 1) % n];
    const double w = cross(p, q);
    a2 += w;
    acc = acc + w * (p + q);
  }
  return (1.0 / (3.0 * a2)) * acc;
}

AreaMoments area_moments(const Polygon& poly) {
  // Moments about the origin, then the parallel-axis shift to the centroid.
  const Vec2 c = centroid(poly);
  AreaMoments m;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2 p = poly[i] - c;
    const Vec2 q = poly[(i + 1) % n] - c;
    const double w = cross(p, q);
    m.ixx += w * (p.y * p.y + p.y * q.y + q.y * q.y) / 12.0;
    m.iyy += w * (p.x * p.x + p.x * q.x + q.x * q.x) / 12.0;
    m.ixy += w * (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) / 24.0;
  }
  if (signed_area(poly) < 0) {
    m = {-m.ixx, -m.iyy, -m.ixy};
  }
  return m;
}

Polygon transformed(const Polygon& poly, const Pose2& pose) {
  Polygon out;
  out.reserve(poly.size());
  for (const Vec2& p : poly) out.push_back(apply(pose, p));
  return out;
}

Polygon translated(const Polygon& poly, Vec2 offset) {
  Polygon out;
  out.reserve(poly.size());
  for (const Vec2& p : poly) out.push_back(p + offset);
  return out;
}

Polygon clip_halfplane(const Polygon& poly, Vec2 n, double c) {
  Polygon out;
  const size_t count = poly.size();
  out.reserve(count + 2);
  for (size_t i = 0; i < count; ++i) {
    const Vec2 p = poly[i];
    const Vec2 q = poly[(i + 1) % count];
    const double dp = dot(n, p) - c;
    const double dq = dot(n, q) - c;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
      const double t = dp / (dp - dq);
      out.push_back(p + t * (q - p));
    }
  }
  return out;
}

Polygon clip_rect(const Polygon& poly, const Rect& rect) {
  Polygon out = clip_halfplane(poly, {1, 0}, rect.x_max);
  out = clip_halfplane(out, {-1, 0}, -rect.x_min);
  out = clip_halfplane(out, {0, 1}, rect.y_max);
  return clip_halfplane(out, {0, -1}, -rect.y_min);
}

Rect bounding_rect(const Polygon& poly) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Rect r{inf, -inf, inf, -inf};
  for (const Vec2& p : poly) {
    r.x_min = std::min(r.x_min, p.x);
    r.x_max = std::max(r.x_max, p.x);
    r.y_min = std::min(r.y_min, p.y);
    r.y_max = std::max(r.y_max, p.y);
  }
  return r;
}

bool rects_overlap(const Rect& a, const Rect& b, double margin) {
  return a.x_min - margin <= b.x_max && b.x_min - margin <= a.x_max &&
         a.y_min - margin <= b.y_max && b.y_min - margin <= a.y_max;
}

Polygon inset_convex(const Polygon& poly, double distance) {
  // Each edge line moves inward by `distance`; new vertex i is where the
  // moved lines of edges (i-1, i) and (i, i+1) meet.
  const size_t n = poly.size();
  Polygon out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[(i + n - 1) % n];
    const Vec2 b = poly[i];
    const Vec2 c = poly[(i + 1) % n];
    const Vec2 d1 = (1.0 / norm(b - a)) * (b - a);
    const Vec2 d2 = (1.0 / norm(c - b)) * (c - b);
    const Vec2 n1{-d1.y, d1.x};  // inward normal for counter-clockwise
    const Vec2 n2{-d2.y, d2.x};
    const Vec2 p1 = b + distance * n1;
    const Vec2 p2 = b + distance * n2;
    const double denom = cross(d1, d2);
    const double t = cross(p2 - p1, d2) / denom;
    out.push_back(p1 + t * d1);
  }
  return out;
}

double inner_clearance_convex(const Polygon& poly, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2 a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    best = std::min(best, cross(e, p - a) / norm(e));
  }
  return best;
}

namespace {
// Projection interval of a polygon on axis `axis`.
void project(const Polygon& poly, Vec2 axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Vec2& p : poly) {
    const double v = dot(axis, p);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

bool separated_on_edges_of(const Polygon& a, const Polygon& b, double margin) {
  for (size_t i = 0, n = a.size(); i < n; ++i) {
    const Vec2 e = a[(i + 1) % n] - a[i];
    // A zero-length edge (a point, a repeated vertex) has no normal; its NaN
    // axis would project to an empty interval and read as a separation.
    if (e.x == 0 && e.y == 0) continue;
    const Vec2 axis = (1.0 / norm(e)) * Vec2{-e.y, e.x};
    double alo, ahi, blo, bhi;
    project(a, axis, alo, ahi);
    project(b, axis, blo, bhi);
    if (ahi + margin < blo || bhi + margin < alo) return true;
  }
  return false;
}
}  // namespace

bool convex_overlap(const Polygon& a, const Polygon& b, double margin) {
  return !separated_on_edges_of(a, b, margin) && !separated_on_edges_of(b, a, margin);
}

bool is_convex_ccw(const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e1 = poly[(i + 1) % n] - poly[i];
    const Vec2 e2 = poly[(i + 2) % n] - poly[(i + 1) % n];
    if (cross(e1, e2) <= 0) return false;
  }
  return true;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

Polygon convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }),
            pts.end());
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  size_t k = 0;
  // Lower chain left to right, then upper chain right to left.
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

}  // namespace flatslide
