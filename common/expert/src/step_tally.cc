#include "flatslide/step_tally.h"

namespace flatslide {

void StepCounts::add(const StepCounts& o) {
  episodes += o.episodes;
  steps += o.steps;
  rejected += o.rejected;
  guard_clipped += o.guard_clipped;
  reach_clipped += o.reach_clipped;
  short_drags += o.short_drags;
  no_progress += o.no_progress;
  repeat_no_progress += o.repeat_no_progress;
  graspable_target += o.graspable_target;
  obstacle_again += o.obstacle_again;
  expert_act += o.expert_act;
}

double target_potential(const TaskStatus& status) {
  double sum = 0;
  for (const ObjectStatus& o : status.objects) {
    if (o.target && !o.graspable) sum += o.goal_distance;
  }
  return sum;
}

namespace {
int graspable_targets(const TaskStatus& status) {
  int n = 0;
  for (const ObjectStatus& o : status.objects) n += o.target && o.graspable ? 1 : 0;
  return n;
}
}  // namespace

void StepTallier::begin(const TaskStatus& start) {
  episode_ = StepCounts{};
  episode_.episodes = 1;
  before_ = start;
  previous_slid_ = -1;
  slides_.assign(start.objects.size(), 0);
}

void StepTallier::observe(int slid, const StepResult& r, bool expert_act) {
  StepCounts& c = episode_;
  ++c.steps;
  if (expert_act) ++c.expert_act;
  const PrimitiveReport& p = r.primitive;
  if (!p.executed) ++c.rejected;
  if (p.executed && (p.table_clipped || p.shove_clipped)) ++c.guard_clipped;
  if (p.executed && p.clipped && !p.table_clipped && !p.shove_clipped) ++c.reach_clipped;
  if (p.executed && p.executed_distance < config_.short_m) ++c.short_drags;
  const bool progress =
      graspable_targets(r.status) > graspable_targets(before_) ||
      target_potential(before_) - target_potential(r.status) >= config_.progress_m;
  if (!progress) ++c.no_progress;
  const bool valid = slid >= 0 && static_cast<size_t>(slid) < slides_.size();
  if (valid) {
    const ObjectStatus& o = before_.objects[static_cast<size_t>(slid)];
    if (!progress && slid == previous_slid_) ++c.repeat_no_progress;
    if (o.target && o.graspable) ++c.graspable_target;
    if (!o.target && slides_[static_cast<size_t>(slid)] > 0) ++c.obstacle_again;
    ++slides_[static_cast<size_t>(slid)];
  }
  previous_slid_ = valid ? slid : -1;
  before_ = r.status;
}

void StepTallier::end(EpisodeEnd end) {
  tally_.by_end[static_cast<size_t>(end)].add(episode_);
  episode_ = StepCounts{};
}

}  // namespace flatslide
