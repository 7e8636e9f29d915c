#include "flatslide/table_guard.h"

#include <algorithm>
#include <limits>

namespace flatslide {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Minkowski difference still - moving: `moving + t dir` meets `still` iff
// t dir lies in it.
Polygon difference_hull(const Polygon& moving, const Polygon& still) {
  std::vector<Vec2> points;
  points.reserve(moving.size() * still.size());
  for (const Vec2& b : still) {
    for (const Vec2& a : moving) points.push_back(b - a);
  }
  return convex_hull(std::move(points));
}

}  // namespace

double table_room(const Rect& table, double margin, Vec2 p, Vec2 dir) {
  double t = kInf;
  const auto bound = [&](double room, double speed) {  // room: m to the line; speed toward it
    if (speed > 1e-12) t = std::min(t, std::max(0.0, room - margin) / speed);
  };
  bound(p.x - table.x_min, -dir.x);
  bound(table.x_max - p.x, dir.x);
  bound(p.y - table.y_min, -dir.y);
  bound(table.y_max - p.y, dir.y);
  return t;
}

double contact_distance(const Polygon& moving, const Polygon& still, Vec2 dir) {
  const Polygon d = difference_hull(moving, still);
  if (d.size() < 3) return kInf;
  // Ray t dir (t >= 0) against the convex polygon: the half-planes of its
  // edges (counter-clockwise, outward normal n, inside n.x <= c).
  double lo = 0, hi = kInf;
  for (size_t i = 0; i < d.size(); ++i) {
    const Vec2 a = d[i], b = d[(i + 1) % d.size()];
    const Vec2 n{b.y - a.y, a.x - b.x};
    const double c = dot(n, a), speed = dot(n, dir);
    if (speed > 1e-15) {
      hi = std::min(hi, c / speed);
    } else if (speed < -1e-15) {
      lo = std::max(lo, c / speed);
    } else if (c < 0) {
      return kInf;  // parallel and outside this edge
    }
  }
  return lo <= hi ? lo : kInf;
}

double across_overlap(const Polygon& a, const Polygon& b, Vec2 dir) {
  const Vec2 across{-dir.y, dir.x};
  const auto extent = [&](const Polygon& p, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec2& v : p) lo = std::min(lo, dot(v, across)), hi = std::max(hi, dot(v, across));
  };
  double alo, ahi, blo, bhi;
  extent(a, alo, ahi);
  extent(b, blo, bhi);
  return std::min(ahi, bhi) - std::max(alo, blo);
}

std::vector<double> shove_start(const std::vector<Polygon>& footprints, int mover, Vec2 dir,
                                double slack, double min_overlap) {
  const size_t n = footprints.size();
  std::vector<double> start(n, kInf);
  std::vector<bool> done(n, false);
  start[size_t(mover)] = 0;
  for (size_t round = 0; round < n; ++round) {  // Dijkstra over n nodes
    size_t m = n;
    for (size_t i = 0; i < n; ++i) {
      if (!done[i] && start[i] < kInf && (m == n || start[i] < start[m])) m = i;
    }
    if (m == n) break;
    done[m] = true;
    for (size_t j = 0; j < n; ++j) {
      if (done[j] || across_overlap(footprints[m], footprints[j], dir) < min_overlap) continue;
      const double t = contact_distance(footprints[m], footprints[j], dir);
      if (t < kInf) start[j] = std::min(start[j], start[m] + std::max(0.0, t - slack));
    }
  }
  return start;
}

double guarded_distance(const std::vector<Polygon>& footprints, const std::vector<Vec2>& centroids,
                        int mover, Vec2 dir, double distance, const Rect& table, double margin,
                        double slack, double min_overlap) {
  const std::vector<double> start = shove_start(footprints, mover, dir, slack, min_overlap);
  double d = distance;
  for (size_t i = 0; i < start.size(); ++i) {
    if (start[i] < d) d = std::min(d, start[i] + table_room(table, margin, centroids[i], dir));
  }
  return d;
}

}  // namespace flatslide
