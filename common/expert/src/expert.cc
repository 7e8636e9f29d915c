#include "flatslide/expert.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "proposals.h"

namespace flatslide {

using expert_internal::Layout;
using expert_internal::Proposal;
using expert_internal::ProposalContext;

namespace {

bool same_shape(const ShapeSpec& a, const ShapeSpec& b) {
  return a.kind == b.kind && a.size_a == b.size_a && a.size_b == b.size_b &&
         a.thickness == b.thickness;
}

// Whether two scenes build the same MuJoCo model (and start alike).
bool same_scene(const Scene& a, const Scene& b) {
  if (a.objects.size() != b.objects.size() || a.table.size_x != b.table.size_x ||
      a.table.size_y != b.table.size_y || a.table.graspable != b.table.graspable) {
    return false;
  }
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec& x = a.objects[i];
    const ObjectSpec& y = b.objects[i];
    if (!same_shape(x.shape, y.shape) || x.target != y.target || x.density != y.density ||
        x.pose.x != y.pose.x || x.pose.y != y.pose.y || x.pose.yaw != y.pose.yaw) {
      return false;
    }
  }
  return true;
}

std::vector<bool> graspable_flags(const TaskStatus& status) {
  std::vector<bool> out;
  for (const ObjectStatus& o : status.objects) out.push_back(o.graspable);
  return out;
}

}  // namespace

double expert_cost_to_go(const SlideEnv& env, const ExpertConfig& config) {
  if (env.status().success()) return 0.0;
  return expert_internal::cost_to_go(expert_internal::make_layout(env.scene(), env.states()),
                                     graspable_flags(env.status()), config, env.config().task,
                                     env.config().sim.primitive);
}

std::string validate_expert_config(const ExpertConfig& c) {
  if (c.max_candidates < 1) return "max_candidates must be at least 1";
  if (!(c.aim_overhang > 0 && c.aim_overhang < 1)) return "aim_overhang must be in (0, 1)";
  if (!(c.aim_overhang_alt > 0 && c.aim_overhang_alt < 1)) {
    return "aim_overhang_alt must be in (0, 1)";
  }
  if (!(c.centroid_safety >= 0)) return "centroid_safety must be >= 0 m";
  if (!(c.corridor_margin >= 0) || !(c.clear_margin >= 0)) {
    return "corridor_margin and clear_margin must be >= 0 m";
  }
  if (!(c.safe_margin >= 0)) return "safe_margin must be >= 0 m";
  if (!(c.max_safe_overhang >= 0 && c.max_safe_overhang < 1)) {
    return "max_safe_overhang must be in [0, 1)";
  }
  if (c.final_margins.empty()) return "final_margins must not be empty";
  for (double m : c.final_margins) {
    if (!(m >= 0)) return "final_margins must be >= 0 m";
  }
  if (!(c.lateral_step > 1e-4)) return "lateral_step must be > 0.0001 m";
  if (!(c.fallback_distance > 0)) return "fallback_distance must be > 0 m";
  if (!(c.revisit_tolerance >= 0)) return "revisit_tolerance must be >= 0 m";
  // The cost-to-go never negative: the look-ahead's cut reads step j's
  // estimate j + h as at least j.
  if (!(c.short_cost >= 0) || !(c.blocker_cost >= 0) || !(c.target_blocker_cost >= 0) ||
      !(c.overhang_risk_cost >= 0)) {
    return "short_cost, blocker_cost, target_blocker_cost and overhang_risk_cost must be >= 0 actions";
  }
  return "";
}

struct ScriptedExpert::Scored {
  const Proposal* proposal = nullptr;
  SlideAction action;
  double score = std::numeric_limits<double>::infinity();  // estimated actions; -1: success
  std::vector<ObjectState> states;                         // after the primitive
};

ScriptedExpert::ScriptedExpert(const ExpertConfig& config) : config_(config) {
  const std::string error = validate_expert_config(config);
  if (!error.empty()) throw std::invalid_argument("ExpertConfig: " + error);
}

ScriptedExpert::~ScriptedExpert() = default;

void ScriptedExpert::begin_episode(const SlideEnv& /*env*/, uint64_t /*episode_seed*/) {
  history_.clear();
}

void ScriptedExpert::ensure_lookahead(const SlideEnv& env, const SimState& now) {
  if (!sim_ || !same_scene(sim_->scene(), env.scene())) {
    sim_ = std::make_unique<Simulator>(env.config().sim, now);
  }
}

bool ScriptedExpert::visited(const std::vector<ObjectState>& states) const {
  for (const std::vector<ObjectState>& seen : history_) {
    bool same = true;
    for (size_t i = 0; i < states.size() && same; ++i) {
      if (states[i].fell != seen[i].fell) same = false;
      else if (!states[i].fell) {
        same = std::hypot(states[i].pose.x - seen[i].pose.x, states[i].pose.y - seen[i].pose.y) <=
               config_.revisit_tolerance;
      }
    }
    if (same) return true;
  }
  return false;
}

// One look-ahead primitive from `start`: empty when it is rejected, unstable
// or drops something; otherwise its score (-1 on success) and end states.
std::optional<ScriptedExpert::Scored> ScriptedExpert::simulate(const SlideEnv& env,
                                                               const SimState& start,
                                                               const SlideAction& action) {
  const EnvConfig& ec = env.config();
  Simulator& sim = *sim_;
  sim.restore(start);
  const PrimitiveReport report = sim.slide(action);
  ++simulated_;
  ++decision_.simulated;
  if (!report.executed || report.unstable) return std::nullopt;
  Scored s;
  s.action = action;
  s.states = sim.object_states();
  const TaskStatus status = evaluate_task(sim.scene(), s.states, ec.sim.workspace, ec.task);
  if (status.any_fell) return std::nullopt;
  if (status.success()) {
    s.score = -1;
    return s;
  }
  s.score = expert_internal::cost_to_go(expert_internal::make_layout(sim.scene(), s.states),
                                        graspable_flags(status), config_, ec.task,
                                        ec.sim.primitive);
  if (visited(s.states)) s.score += config_.revisit_penalty;
  return s;
}

// A final slide that missed its aimed centroid position, retried once with
// the distance corrected by the miss (m along the edge normal).
std::optional<ScriptedExpert::Scored> ScriptedExpert::corrected(const SlideEnv& env,
                                                                const SimState& start,
                                                                const Proposal& p,
                                                                const Scored& first) {
  const ObjectState& after = first.states[p.action.object];
  const double inside = p.edge_c - dot(p.edge_n, {after.pose.x, after.pose.y});
  const double miss = inside - p.goal_inside;  // > 0: stopped short
  if (std::abs(miss) <= config_.correction_tolerance) return std::nullopt;
  SlideAction a = first.action;
  const double un = dot(p.edge_n, {std::cos(a.angle), std::sin(a.angle)});
  if (un < 0.05) return std::nullopt;
  a.distance += std::clamp(miss / un, -config_.max_correction, config_.max_correction);
  const PrimitiveConfig& bounds = env.config().sim.primitive;
  if (a.distance < bounds.d_min || a.distance > bounds.d_max) return std::nullopt;
  return simulate(env, start, a);
}

// Simulates up to max_candidates proposals (step 5); the best survivor.
std::optional<SlideAction> ScriptedExpert::best_of(const SlideEnv& env,
                                                   const std::vector<Proposal>& proposals) {
  const SimState start = env.save();
  ensure_lookahead(env, start);
  std::optional<Scored> best;
  const size_t n = std::min(proposals.size(), static_cast<size_t>(config_.max_candidates));
  for (size_t i = 0; i < n; ++i) {
    const Proposal& p = proposals[i];
    std::optional<Scored> s = simulate(env, start, p.action);
    if (s && s->score >= 0 && p.goal_inside >= 0) {
      std::optional<Scored> retry = corrected(env, start, p, *s);
      if (retry && retry->score < s->score) s = retry;
    }
    if (!s) continue;
    s->proposal = &p;
    if (!best || s->score < best->score) best = s;
    if (s->score < 0 || s->score <= p.prior - 1 + config_.good_enough) break;
  }
  if (!best) return std::nullopt;
  decision_.kind = best->proposal->kind;
  decision_.prior = best->proposal->prior;
  decision_.score = best->score;
  return best->action;
}

SlideAction ScriptedExpert::act(const SlideEnv& env) {
  if (env.steps() == 0) history_.clear();
  history_.push_back(env.states());
  ProposalContext ctx;
  ctx.cfg = &config_;
  ctx.task = &env.config().task;
  ctx.bounds = &env.config().sim.primitive;
  ctx.graspable = graspable_flags(env.status());
  ctx.slidable = env.slidable();
  const Layout layout = expert_internal::make_layout(env.scene(), env.states());

  const std::vector<Proposal> proposals = expert_internal::make_proposals(layout, ctx);
  decision_ = {};
  decision_.proposals = static_cast<int>(proposals.size());
  if (auto a = best_of(env, proposals)) return *a;
  const std::vector<Proposal> fallback = expert_internal::fallback_proposals(layout, ctx);
  if (auto a = best_of(env, fallback)) return *a;
  // Nothing survives the look-ahead: the gentlest version of the best idea.
  if (!proposals.empty()) {
    decision_.kind = "last_resort";
    SlideAction a = proposals.front().action;
    a.distance *= 0.5;
    return a;
  }
  for (size_t k = 0; k < ctx.slidable.size(); ++k) {
    if (ctx.slidable[k]) return {static_cast<int>(k), ctx.bounds->d_min, 0};
  }
  return {0, ctx.bounds->d_min, 0};
}

}  // namespace flatslide
