// The scripted expert: geometric proposals checked by a simulated one-step
// look-ahead. Its episodes are the RL demonstration buffer and a baseline.
//
// Frames and units: the table frame (geometry.h); metres, radians.
//
// Algorithm (one act() call):
//  1. Layout. Footprints of all objects at their current poses (env.states()).
//  2. Plans. For every target that is not graspable and every graspable edge
//     E (outward normal n, tangent t): the shift s along n that brings the
//     target's overhang past E to aim_overhang (bisection with half-plane
//     clipping), limited so the centroid stays com_margin + centroid_safety
//     inside E.
//     Its corridor is hull(F u F + s n); a blocker is any other object whose
//     footprint meets it (convex_overlap with corridor_margin).
//  3. Cost-to-go h(layout), in estimated actions: a graspable target costs
//     0; another costs, at its cheapest edge, 1 + s / d_max, plus short_cost
//     when even the centroid exactly com_margin inside leaves the overhang
//     below the task's minimum (small triangles and discs: no slide helps,
//     only a rotation would), plus blocker_cost per non-target blocker
//     (target_blocker_cost per target blocker); plus overhang_risk_cost
//     times each non-target's overhang fraction beyond overhang_risk_free.
//  4. Proposals, for every non-graspable target and graspable edge:
//     a. direct: slide along n by min(s, d_max), also for aim_overhang_alt
//        and "final" slides that put the centroid final_margins inside the
//        task's com_margin (the deepest overhang allowed); a final shift
//        under glance_below is also made as two glancing slides (glance_length
//        along +-t with the shift along n), far finer along n than a short push;
//     b. angled: along n turned by +-angle_offsets, to the same overhang;
//     c. detour: the smallest lateral shift (steps of lateral_step along +-t,
//        up to d_max) after which the corridor is free, as a lateral slide and
//        as one diagonal slide straight to the goal;
//     d. clearing: each blocker moved out of the corridor along +-t, along
//        (+-t + n)/sqrt(2) and along n, by the distance that clears the
//        corridor plus clear_margin (at most d_max).
//     Proposals whose moved object would end with its centroid less than
//     safe_margin inside the table, or (non-targets; targets past
//     non-graspable edges) overhang more than max_safe_overhang, are
//     dropped. Each is given a prior = 1 + h(predicted layout, only the
//     moved object displaced) + sweep_penalty per other object its swept
//     hull meets; near-duplicates are merged.
//  5. Look-ahead. The max_candidates proposals with the lowest prior (ties:
//     generation order) are simulated from the current SimState in a private
//     Simulator. A result where something falls, the physics is unstable or
//     the primitive is rejected is discarded; a result that succeeds is taken
//     at once, and so is one whose score is within good_enough of its prior
//     minus one (it did what the geometry predicted; later proposals have
//     higher priors). A final slide whose target misses its aimed position
//     along n by more than correction_tolerance (the pusher lags or
//     overshoots by a millimetre or two) is simulated once more with the
//     distance corrected by miss / (u·n), at most max_correction. The score
//     is h(simulated layout), plus revisit_penalty if the result returns to
//     a layout already visited this episode (every object within
//     revisit_tolerance). The lowest score wins (ties: lower prior).
//  6. Fallback when every candidate is discarded: slides of every slidable
//     object toward the table centre (fallback_distance), simulated likewise;
//     if none survives, the first proposal with half its distance.
//
// Deterministic: the same config and state give the same action (the
// look-ahead simulator is deterministic and ties go to the earlier proposal;
// the expert draws no random numbers, so seeds do not change it).
// Cost: at most 2 x max_candidates primitives per stage (a retry each), two
// stages (proposals, fallback), about 10-40 ms CPU each; typically 2-3 per
// act() thanks to the early exit. Not thread-safe (owns a Simulator).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flatslide/policy.h"

namespace flatslide {

namespace expert_internal {
struct Proposal;
}  // namespace expert_internal

struct ExpertConfig {
  int max_candidates = 12;          // primitives simulated per act() (before fallback)
  double aim_overhang = 0.32;       // fraction of a target's area past the edge aimed at
  double aim_overhang_alt = 0.42;   // a second, deeper aim for direct slides
  double centroid_safety = 0.004;   // m, aimed centroid this much farther inside the
                                    // edge than TaskConfig::com_margin requires
  // m beyond TaskConfig::com_margin: final slides put the centroid this far
  // inside the edge (the deepest overhang the task allows, for small shapes
  // such as discs and triangles that barely reach the minimum).
  std::vector<double> final_margins = {0.0004, 0.0015, 0.003};
  double glance_below = 0.012;      // m, final shifts shorter than this are also
  double glance_length = 0.04;      // m, made as glancing slides this long along the
                                    // edge (the pusher's lag then falls along the edge)
  double max_correction = 0.02;     // m, largest distance change of a corrected retry
  double correction_tolerance = 0.0003;  // m, final slides missing their aim by more
                                         // are simulated once more, corrected
  double good_enough = 0.02;        // actions: a result this close to its prior ends
                                    // the look-ahead early
  double short_cost = 1.0;          // actions, when a target cannot reach the task's
                                    // overhang at an edge in its current yaw
  double corridor_margin = 0.004;   // m, clearance counted as blocking a corridor
  double clear_margin = 0.012;      // m, blocker moved this far beyond the corridor
  double safe_margin = 0.02;        // m, predicted centroids kept this inside the table
  double max_safe_overhang = 0.3;   // fraction a non-target may be predicted to overhang
  double blocker_cost = 1.0;        // actions, per non-target blocker of a corridor
  double target_blocker_cost = 0.5; // actions, per target blocking another's corridor
  double overhang_risk_free = 0.15; // fraction, non-target overhang not yet penalised
  double overhang_risk_cost = 2.0;  // actions per unit of overhang fraction beyond it
  double sweep_penalty = 0.5;       // prior only: per object met by a swept hull
  double revisit_penalty = 0.5;     // actions, for returning to a visited layout
  double revisit_tolerance = 0.005; // m, every centroid this close: same layout
  double lateral_step = 0.01;       // m, detour search step
  std::vector<double> angle_offsets = {0.35, 0.7};  // rad, angled slides (both signs)
  double fallback_distance = 0.04;  // m, slides toward the table centre
  uint64_t seed = 1;                // unused today (no randomness); kept for variants
};

// Empty when valid, otherwise a sentence naming the bad field.
std::string validate_expert_config(const ExpertConfig& config);

// The expert's cost-to-go h (step 3 above) of `env`'s current layout:
// estimated actions still needed, 0 when every target is graspable. Reads
// only object poses and shapes (what perception gives) and the task.
double expert_cost_to_go(const SlideEnv& env, const ExpertConfig& config = {});

// Why act() chose what it chose (for traces and tests).
struct ExpertDecision {
  std::string kind;     // proposal kind ("direct", "clear", ...) or "last_resort"
  double prior = 0;     // its prior, estimated actions
  double score = 0;     // look-ahead score (estimated actions left); -1: success
  int proposals = 0;    // proposals generated
  int simulated = 0;    // primitives simulated for this decision
};

class ScriptedExpert : public Policy {
 public:
  // Throws std::invalid_argument (validate_expert_config's sentence).
  explicit ScriptedExpert(const ExpertConfig& config = {});
  ~ScriptedExpert() override;

  void begin_episode(const SlideEnv& env, uint64_t episode_seed) override;
  SlideAction act(const SlideEnv& env) override;
  std::string_view name() const override { return "expert"; }

  const ExpertConfig& config() const { return config_; }
  // Primitives simulated by the look-ahead since construction.
  long simulated() const { return simulated_; }
  const ExpertDecision& last_decision() const { return decision_; }

 private:
  struct Scored;
  // Builds the look-ahead simulator when the env's scene (model) changed.
  void ensure_lookahead(const SlideEnv& env, const SimState& now);
  // Simulates up to max_candidates of `proposals` (step 5); none survives: empty.
  std::optional<SlideAction> best_of(const SlideEnv& env,
                                     const std::vector<expert_internal::Proposal>& proposals);
  std::optional<Scored> simulate(const SlideEnv& env, const SimState& start,
                                 const SlideAction& action);
  std::optional<Scored> corrected(const SlideEnv& env, const SimState& start,
                                  const expert_internal::Proposal& p, const Scored& first);
  bool visited(const std::vector<ObjectState>& states) const;

  ExpertConfig config_;
  std::unique_ptr<Simulator> sim_;
  std::vector<std::vector<ObjectState>> history_;  // layouts seen this episode
  long simulated_ = 0;
  ExpertDecision decision_;
};

}  // namespace flatslide
