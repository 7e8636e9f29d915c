// Challenging scenes (the paper's c3/c6/c9): every target boxed in, each of
// its straight slides toward a graspable edge blocked by a non-target.
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "placement.h"

namespace flatslide {

namespace {

constexpr int kTriesPerTarget = 300;
constexpr int kTriesPerFiller = 300;

std::vector<Edge> graspable_edges(const TableSpec& table) {
  std::vector<Edge> out;
  for (Edge e : kAllEdges) {
    if (table.graspable[static_cast<int>(e)]) out.push_back(e);
  }
  return out;
}

// Interval of dot(axis, p) over the polygon.
void extent(const Polygon& poly, Vec2 axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (Vec2 p : poly) {
    lo = std::min(lo, dot(axis, p));
    hi = std::max(hi, dot(axis, p));
  }
}

// Metres between the footprint's leading point and the edge's clearance line.
double corridor_room(const Polygon& fp, const TableSpec& table, Edge edge, double clearance) {
  Vec2 n;
  double c, lo, hi;
  edge_line(table, edge, n, c);
  extent(fp, n, lo, hi);
  return c - clearance - hi;
}

bool place_targets(scenegen_detail::Placer& placer, SceneRng& rng, int n_targets,
                   double min_room) {
  const std::vector<Edge> edges = graspable_edges(placer.table());
  const double clearance = placer.config().edge_clearance;
  auto roomy = [&](const Polygon& fp) {
    return std::all_of(edges.begin(), edges.end(), [&](Edge e) {
      return corridor_room(fp, placer.table(), e, clearance) >= min_room;
    });
  };
  for (int i = 0; i < n_targets; ++i) {
    if (!placer.add_anywhere(rng, /*target=*/true, kTriesPerTarget, roomy)) return false;
  }
  return true;
}

// One candidate blocker in front of target `t` toward `edge`: its centroid
// laterally within the middle half of the target's width, its near side
// between min_gap and the clearance line (biased toward the target).
bool try_blocker(scenegen_detail::Placer& placer, SceneRng& rng, int t, Edge edge) {
  const SceneGenConfig& cfg = placer.config();
  Vec2 n;
  double c;
  edge_line(placer.table(), edge, n, c);
  const Vec2 u{-n.y, n.x};  // along the edge
  double t_lo, t_hi, l_lo, l_hi, b_lo, b_hi;
  extent(placer.footprints()[t], n, t_lo, t_hi);
  extent(placer.footprints()[t], u, l_lo, l_hi);
  const ShapeSpec shape = scenegen_detail::sample_shape(cfg, rng);
  const double yaw = scenegen_detail::sample_yaw(rng);
  extent(world_footprint(shape, {0, 0, yaw}), n, b_lo, b_hi);
  const double slack = (c - cfg.edge_clearance) - (t_hi + cfg.min_gap) - (b_hi - b_lo);
  const double s = rng.uniform01();
  const double w = rng.uniform(-0.25, 0.25);
  if (slack < 0) {
    placer.reject();
    return false;
  }
  const double along = t_hi + cfg.min_gap + s * s * slack - b_lo;
  const double lateral = 0.5 * (l_lo + l_hi) + w * (l_hi - l_lo);
  const Vec2 p = along * n + lateral * u;
  return placer.try_add(shape, {p.x, p.y, yaw}, /*target=*/false);
}

bool place_blocker(scenegen_detail::Placer& placer, SceneRng& rng, int t, Edge edge,
                   int tries) {
  for (int i = 0; i < tries && !placer.exhausted(); ++i) {
    if (try_blocker(placer, rng, t, edge)) return true;
  }
  return false;
}

// Blocks every corridor of the first n_targets objects; fills the rest.
bool place_obstacles(scenegen_detail::Placer& placer, SceneRng& rng, int n_targets,
                     int n_obstacles, const ChallengeOptions& options) {
  for (int t = 0; t < n_targets; ++t) {
    for (Edge e : graspable_edges(placer.table())) {
      while (!corridor_blocked(placer.scene(), t, e, options.core_fraction)) {
        if (n_obstacles == 0) return false;
        if (!place_blocker(placer, rng, t, e, options.blocker_tries)) return false;
        --n_obstacles;
      }
    }
  }
  for (; n_obstacles > 0; --n_obstacles) {
    if (!placer.add_anywhere(rng, /*target=*/false, kTriesPerFiller)) return false;
  }
  return true;
}

}  // namespace

Polygon slide_corridor(const TableSpec& table, const Polygon& footprint, Edge edge) {
  Vec2 n;
  double c, lo, hi;
  edge_line(table, edge, n, c);
  extent(footprint, n, lo, hi);
  const double d = c - hi;
  std::vector<Vec2> pts = footprint;
  if (d > 0) {
    for (Vec2 p : footprint) pts.push_back(p + d * n);
  }
  return convex_hull(std::move(pts));
}

bool corridor_blocked(const Scene& scene, int target, Edge edge, double core_fraction) {
  const ObjectSpec& t = scene.objects[target];
  Polygon fp = world_footprint(t);
  if (core_fraction > 0) {
    fp = inset_convex(fp, core_fraction * inner_clearance_convex(fp, {t.pose.x, t.pose.y}));
  }
  const Polygon corridor = slide_corridor(scene.table, fp, edge);
  for (const ObjectSpec& o : scene.objects) {
    if (!o.target && convex_overlap(corridor, world_footprint(o))) return true;
  }
  return false;
}

bool is_challenging(const Scene& scene) {
  const std::vector<Edge> edges = graspable_edges(scene.table);
  if (edges.empty() || scene.target_count() == 0) return false;
  for (size_t t = 0; t < scene.objects.size(); ++t) {
    if (!scene.objects[t].target) continue;
    const Polygon fp = world_footprint(scene.objects[t]);
    for (Edge e : edges) {
      if (corridor_room(fp, scene.table, e, /*clearance=*/0) <= 0) return false;
      if (!corridor_blocked(scene, static_cast<int>(t), e)) return false;
    }
  }
  return true;
}

Scene challenging_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                        const SceneGenConfig& config, int n_objects, int n_targets,
                        SceneRng& rng, const ChallengeOptions& options) {
  scenegen_detail::validate_request(config, n_objects, n_targets);
  if (n_targets == 0 || n_targets == n_objects || graspable_edges(table).empty()) {
    throw std::invalid_argument(
        "scenegen: a challenging scene needs >= 1 target, >= 1 non-target and a "
        "graspable edge; got n_objects=" + std::to_string(n_objects) +
        ", n_targets=" + std::to_string(n_targets));
  }
  scenegen_detail::Placer placer(table, workspace, config);
  while (!placer.exhausted()) {
    placer.clear();
    if (!place_targets(placer, rng, n_targets, options.min_corridor_room)) continue;
    if (!place_obstacles(placer, rng, n_targets, n_objects - n_targets, options)) continue;
    if (is_challenging(placer.scene())) return placer.take_shuffled(rng);
  }
  placer.fail("challenging", n_objects);
}

Scene challenging_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                        const SceneGenConfig& config, int n_objects, int n_targets,
                        uint64_t seed, const ChallengeOptions& options) {
  SceneRng rng(seed);
  return challenging_scene(table, workspace, config, n_objects, n_targets, rng, options);
}

}  // namespace flatslide
