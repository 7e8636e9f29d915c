#include "proposals.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flatslide::expert_internal {

namespace {

Vec2 rotated(Vec2 v, double a) {
  return {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y};
}

Polygon swept_hull(const Polygon& f, Vec2 offset) {
  std::vector<Vec2> pts = f;
  for (Vec2 v : f) pts.push_back(v + offset);
  return convex_hull(pts);
}

// Span [lo, hi] of the polygon's projection on unit axis a.
void project(const Polygon& poly, Vec2 a, double& lo, double& hi) {
  lo = 1e9;
  hi = -1e9;
  for (Vec2 v : poly) {
    lo = std::min(lo, dot(a, v));
    hi = std::max(hi, dot(a, v));
  }
}

// Whether object k may safely end `offset` away (the drop rules of step 4).
bool safe_end(const Layout& l, int k, Vec2 offset, const ProposalContext& ctx) {
  const Vec2 c = l.centroids[k] + offset;
  const Polygon f = translated(l.footprints[k], offset);
  const ExpertConfig& cfg = *ctx.cfg;
  if (l.target[k]) {
    return inside_distance(l.table, c) >= ctx.task->com_margin &&
           max_overhang_ungraspable(f, l.areas[k], l.table) <= cfg.max_safe_overhang;
  }
  return inside_distance(l.table, c) >= cfg.safe_margin &&
         max_overhang(f, l.areas[k], l.table) <= cfg.max_safe_overhang;
}

class Builder {
 public:
  Builder(const Layout& l, const ProposalContext& ctx) : l_(l), ctx_(ctx) {}

  // Adds the slide of object k by d (capped at d_max) along unit u; false
  // when dropped.
  bool add(int k, Vec2 u, double d, const char* kind) {
    if (!ctx_.slidable[k]) return false;
    d = std::min(d, ctx_.bounds->d_max);
    if (d < 0.0015 || d < ctx_.bounds->d_min) return false;
    const Vec2 offset = d * u;
    if (!safe_end(l_, k, offset, ctx_)) return false;
    const Layout after = moved(l_, k, offset);
    const ExpertConfig& cfg = *ctx_.cfg;
    double prior = 1 + cost_to_go(after, graspable_all(after, *ctx_.task), cfg, *ctx_.task,
                                  *ctx_.bounds);
    const Polygon sweep = swept_hull(l_.footprints[k], offset);
    prior += cfg.sweep_penalty * static_cast<double>(objects_in(l_, sweep, 0.002, k).size());
    Proposal p;
    p.action = {k, d, std::atan2(u.y, u.x)};
    p.prior = prior;
    p.kind = kind;
    out_.push_back(p);
    return true;
  }
  Proposal& last() { return out_.back(); }
  std::vector<Proposal>& out() { return out_; }

 private:
  const Layout& l_;
  const ProposalContext& ctx_;
  std::vector<Proposal> out_;
};

// Direct slides along n to the plan's aims.
void direct(const Layout& l, const Plan& p, const ProposalContext& ctx, Builder& b) {
  const int t = p.target;
  b.add(t, p.edge.n, p.shift, "direct");
  const double alt = shift_for_overhang(l.footprints[t], l.areas[t], l.centroids[t], p.edge.n,
                                        p.edge, ctx.cfg->aim_overhang_alt,
                                        aim_margin(*ctx.cfg, *ctx.task));
  if (std::abs(alt - p.shift) > 0.004) b.add(t, p.edge.n, alt, "direct");
}

// Final slides to the deepest allowed overhang, short ones also glancing.
void finals(const Layout& l, const Plan& p, const ProposalContext& ctx, Builder& b) {
  const ExpertConfig& cfg = *ctx.cfg;
  for (double m : cfg.final_margins) {
    const double inside = ctx.task->com_margin + m;
    const double s = shift_to_margin(l.centroids[p.target], p.edge, inside);
    if (s > ctx.bounds->d_max) continue;
    std::vector<Vec2> moves = {s * p.edge.n};
    if (s < cfg.glance_below) {
      moves.push_back(cfg.glance_length * p.edge.t + s * p.edge.n);
      moves.push_back(-cfg.glance_length * p.edge.t + s * p.edge.n);
    }
    for (Vec2 v : moves) {
      if (!b.add(p.target, (1 / norm(v)) * v, norm(v), "final")) continue;
      b.last().edge_n = p.edge.n;
      b.last().edge_c = p.edge.c;
      b.last().goal_inside = inside;
    }
  }
}

// Slides at +-angle_offsets from n, to the plan's aim.
void angled(const Layout& l, const Plan& p, const ProposalContext& ctx, Builder& b) {
  const int t = p.target;
  for (double a : ctx.cfg->angle_offsets) {
    for (double sign : {1.0, -1.0}) {
      const Vec2 u = rotated(p.edge.n, sign * a);
      const double s = shift_for_overhang(l.footprints[t], l.areas[t], l.centroids[t], u, p.edge,
                                          ctx.cfg->aim_overhang, aim_margin(*ctx.cfg, *ctx.task));
      if (s > 0) b.add(t, u, s, "angled");
    }
  }
}

// Smallest lateral shift (either way) that frees the corridor.
void detours(const Layout& l, const Plan& p, const ProposalContext& ctx, Builder& b) {
  const ExpertConfig& cfg = *ctx.cfg;
  const int t = p.target;
  for (double sign : {1.0, -1.0}) {
    for (double d = cfg.lateral_step; d <= ctx.bounds->d_max + 1e-9; d += cfg.lateral_step) {
      const Vec2 side = (sign * d) * p.edge.t;
      if (!safe_end(l, t, side, ctx)) break;
      const Plan q = make_plan(moved(l, t, side), t, p.edge, cfg, *ctx.task, *ctx.bounds);
      if (!q.blockers.empty()) continue;
      b.add(t, sign * p.edge.t, d, "detour");
      const Vec2 goal = side + q.shift * p.edge.n;
      b.add(t, (1 / norm(goal)) * goal, norm(goal), "diagonal");
      break;
    }
  }
}

// Moves of each blocker out of the corridor.
void clearing(const Layout& l, const Plan& p, const ProposalContext& ctx, Builder& b) {
  const double m = ctx.cfg->clear_margin;
  const Vec2 n = p.edge.n, t = p.edge.t;
  double c_lo, c_hi, cn_lo, cn_hi;
  project(p.corridor, t, c_lo, c_hi);
  project(p.corridor, n, cn_lo, cn_hi);
  for (int k : p.blockers) {
    double b_lo, b_hi, bn_lo, bn_hi;
    project(l.footprints[k], t, b_lo, b_hi);
    project(l.footprints[k], n, bn_lo, bn_hi);
    const double plus = c_hi - b_lo + m, minus = b_hi - c_lo + m;
    b.add(k, t, plus, "clear");
    b.add(k, -1.0 * t, minus, "clear");
    const double r2 = std::numbers::sqrt2;
    b.add(k, (1 / r2) * (t + n), plus * r2, "clear");
    b.add(k, (1 / r2) * (n - t), minus * r2, "clear");
    b.add(k, n, cn_hi - bn_lo + m, "clear");
  }
}

bool near_duplicate(const Proposal& a, const Proposal& b) {
  double da = std::abs(a.action.angle - b.action.angle);
  da = std::min(da, 2 * std::numbers::pi - da);
  return a.action.object == b.action.object && da < 0.03 &&
         std::abs(a.action.distance - b.action.distance) < 0.003;
}

std::vector<Proposal> sorted_unique(std::vector<Proposal> all) {
  std::stable_sort(all.begin(), all.end(),
                   [](const Proposal& a, const Proposal& b) { return a.prior < b.prior; });
  std::vector<Proposal> out;
  for (const Proposal& p : all) {
    const bool dup = std::any_of(out.begin(), out.end(),
                                 [&](const Proposal& q) { return near_duplicate(p, q); });
    if (!dup) out.push_back(p);
  }
  return out;
}

}  // namespace

std::vector<Proposal> make_proposals(const Layout& layout, const ProposalContext& ctx) {
  Builder b(layout, ctx);
  for (int t = 0; t < layout.size(); ++t) {
    if (!layout.target[t] || layout.fell[t] || ctx.graspable[t]) continue;
    for (const EdgeFrame& e : graspable_edges(layout.table)) {
      const Plan p = make_plan(layout, t, e, *ctx.cfg, *ctx.task, *ctx.bounds);
      direct(layout, p, ctx, b);
      finals(layout, p, ctx, b);
      angled(layout, p, ctx, b);
      if (p.blockers.empty()) continue;
      detours(layout, p, ctx, b);
      clearing(layout, p, ctx, b);
    }
  }
  return sorted_unique(std::move(b.out()));
}

std::vector<Proposal> fallback_proposals(const Layout& layout, const ProposalContext& ctx) {
  Builder b(layout, ctx);
  for (int k = 0; k < layout.size(); ++k) {
    if (layout.fell[k]) continue;
    const Vec2 to_centre = -1.0 * layout.centroids[k];
    const double d = norm(to_centre);
    if (d < 1e-3) continue;
    b.add(k, (1 / d) * to_centre, std::min(ctx.cfg->fallback_distance, d), "fallback");
  }
  return sorted_unique(std::move(b.out()));
}

}  // namespace flatslide::expert_internal
