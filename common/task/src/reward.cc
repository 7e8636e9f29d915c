#include "flatslide/reward.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flatslide {
namespace {

void check_size(const char* what, size_t got, size_t want) {
  if (got != want) {
    throw std::invalid_argument(std::string("RewardTracker: ") + what + " has " +
                                std::to_string(got) + " objects, expected " + std::to_string(want));
  }
}

}  // namespace

RewardTracker::RewardTracker(const TaskStatus& initial,
                             const std::vector<ObjectState>& initial_states,
                             const RewardConfig& config)
    : config_(config) {
  const size_t n = initial.objects.size();
  check_size("initial_states", initial_states.size(), n);
  for (size_t i = 0; i < n; ++i) {
    const ObjectStatus& s = initial.objects[i];
    target_.push_back(s.target);
    start_goal_distance_.push_back(s.goal_distance);
    start_positions_.push_back({initial_states[i].pose.x, initial_states[i].pose.y});
    paid_.push_back(s.graspable);
  }
}

bool RewardTracker::came_closer(size_t i, int t1, const TaskStatus& after,
                                const std::vector<ObjectState>& after_states) const {
  if (config_.extra_reading == ExtraReading::kOwnGoal) {
    return after.objects[i].goal_distance < start_goal_distance_[i] && !after_states[i].fell;
  }
  const Pose2& goal = after_states[t1].pose;  // T_1g
  const Pose2& now = after_states[i].pose;
  const double d1 = std::hypot(start_positions_[i].x - goal.x, start_positions_[i].y - goal.y);
  const double d2 = std::hypot(now.x - goal.x, now.y - goal.y);
  return d2 < d1;
}

double RewardTracker::extra_for(int t1, const TaskStatus& after,
                                const std::vector<ObjectState>& after_states) const {
  int n0 = 0;
  int nt = 0;
  for (size_t i = 0; i < target_.size(); ++i) {
    if (!target_[i] || static_cast<int>(i) == t1) continue;
    ++n0;
    if (came_closer(i, t1, after, after_states)) ++nt;
  }
  return n0 == 0 ? 0.0 : static_cast<double>(nt) / n0;
}

double RewardTracker::potential(const TaskStatus& s) const {
  if (config_.shaping_weight == 0) return 0;
  double sum = 0;
  for (const ObjectStatus& o : s.objects) {
    if (!o.target) continue;
    sum += o.fell ? config_.shaping_cap : std::min(o.goal_distance, config_.shaping_cap);
  }
  return -config_.shaping_weight * sum;
}

StepReward RewardTracker::step(const TaskStatus& before, const TaskStatus& after,
                               const std::vector<ObjectState>& after_states) {
  const size_t n = target_.size();
  check_size("before", before.objects.size(), n);
  check_size("after", after.objects.size(), n);
  check_size("after_states", after_states.size(), n);
  StepReward r;
  if (config_.sparse) r.sparse = after.success() ? 0.0 : -1.0;
  double extra = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!target_[i] || before.objects[i].graspable || !after.objects[i].graspable) continue;
    ++r.newly_graspable;
    if (paid_[i]) continue;
    paid_[i] = true;
    extra += extra_for(static_cast<int>(i), after, after_states);
  }
  if (config_.extra) r.extra = extra;
  if (after.any_fell && !before.any_fell) r.fall = -config_.fall_penalty;
  r.shaping = potential(after) - potential(before);
  r.total = r.sparse + config_.extra_weight * r.extra + r.fall + r.shaping;
  return r;
}

}  // namespace flatslide
