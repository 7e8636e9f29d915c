// The reward of one step: the paper's sparse reward (eq. 8) plus its extra
// reward for associated actions (section 4.3, eq. 9).
#pragma once

#include <vector>

#include "flatslide/task.h"

namespace flatslide {

struct StepReward {
  double total = 0;         // sparse + extra_weight * extra + fall + shaping
  double sparse = 0;        // 0 or -1 (0 when RewardConfig::sparse is off)
  double fall = 0;          // -fall_penalty on the step something fell, else 0
  double shaping = 0;       // Phi(after) - Phi(before), RewardConfig::shaping_weight
  double extra = 0;         // sum of r_e this step (0 when RewardConfig::extra is off)
  int newly_graspable = 0;  // targets graspable after the step, not before it
};

// Tracks one episode. Our exact reading of the paper:
//
// Sparse (eq. 8): 0 when the step ends in success (every target graspable,
// nothing fell: TaskStatus::success()), otherwise -1.
//
// Extra (eq. 9): the goal distances d_i(0) (ObjectStatus::goal_distance, m)
// of all targets are recorded at episode start. When target T1 becomes
// graspable at this step (not graspable in `before`, graspable in `after`)
// for the first time in the episode, with the other targets i != T1:
//   d1 = d_i(0), d2 = goal distance of i in `after`,
//   n_0 = number of other targets,
//   n_t = number of other targets with d2 < d1 that did not fall,
//   r_e = n_t / n_0 (0 when n_0 = 0).
// `extra` is the sum of r_e over the targets that became graspable at this
// step. A target pays once per episode: one that drops out and comes back
// earns nothing again, and one already graspable at episode start never
// pays. Whether the extra reward is on does not change which targets have
// paid. The exclusion of fallen targets from n_t is ours: a target that fell
// off past the edge is not "closer to its goal". That is the default
// reading, ExtraReading::kOwnGoal; kTowardT1 reads the paper's text
// literally (task.h).
//
// Not thread-safe (one tracker per episode and thread).
class RewardTracker {
 public:
  // `initial` and `initial_states` describe the scene at episode start.
  // Throws std::invalid_argument when their sizes differ.
  RewardTracker(const TaskStatus& initial, const std::vector<ObjectState>& initial_states,
                const RewardConfig& config);

  // Reward for the step from `before` to `after`. The three arguments are
  // indexed like `initial`; throws std::invalid_argument otherwise.
  StepReward step(const TaskStatus& before, const TaskStatus& after,
                  const std::vector<ObjectState>& after_states);

  // Target centroids at episode start (table frame, m): the paper's p_i.
  // Non-targets hold their start position too.
  const std::vector<Vec2>& start_positions() const { return start_positions_; }
  // Whether object i has earned (or forfeited, when graspable at start) its
  // extra reward in this episode.
  bool has_paid(int i) const { return paid_[i]; }

 private:
  double potential(const TaskStatus& s) const;  // Phi of the shaping term
  double extra_for(int t1, const TaskStatus& after,
                   const std::vector<ObjectState>& after_states) const;
  // Whether target i counts in n_t for T1 (RewardConfig::extra_reading).
  bool came_closer(size_t i, int t1, const TaskStatus& after,
                   const std::vector<ObjectState>& after_states) const;

  RewardConfig config_;
  std::vector<bool> target_;
  std::vector<double> start_goal_distance_;  // m, d1 per object
  std::vector<Vec2> start_positions_;
  std::vector<bool> paid_;
};

}  // namespace flatslide
