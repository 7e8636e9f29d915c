// What the steps of an episode did, tallied by how the episode ended: the
// measurement behind "why do nine-object episodes run into the step limit".
// Plain data in, counts out; the caller steps the env (tools/step_tally).
//
// A step makes progress when a target becomes graspable or the targets'
// potential falls by at least progress_m: the sum over targets not yet
// graspable of ObjectStatus::goal_distance (m), graspable ones counting 0.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flatslide/env.h"

namespace flatslide {

struct StepTallyConfig {
  double short_m = 0.003;     // m, an executed drag shorter than this is "short"
  double progress_m = 0.001;  // m, the least fall of the targets' potential that counts
};

// Counts over steps (a step may fall in several).
struct StepCounts {
  int64_t episodes = 0;
  int64_t steps = 0;
  int64_t rejected = 0;           // the simulator refused the primitive
  int64_t guard_clipped = 0;      // shortened by the table or the shove guard
  int64_t reach_clipped = 0;      // shortened by bounds or reach alone
  int64_t short_drags = 0;        // executed distance < short_m
  int64_t no_progress = 0;        // no progress (header)
  int64_t repeat_no_progress = 0; // the previous step's object again, and no progress
  int64_t graspable_target = 0;   // slid a target that was graspable already
  int64_t obstacle_again = 0;     // slid a non-target slid before in the episode
  int64_t expert_act = 0;         // the slide was the scripted expert's act at that state
  void add(const StepCounts& o);
};

// Per episode end (success, fell, step_limit, unstable); kNone unused.
struct StepTally {
  std::array<StepCounts, 5> by_end;
  const StepCounts& of(EpisodeEnd end) const { return by_end[static_cast<size_t>(end)]; }
};

class StepTallier {
 public:
  explicit StepTallier(StepTallyConfig config = {}) : config_(config) {}
  // Before an episode's first step: the status after reset.
  void begin(const TaskStatus& start);
  // One step: the slid object (-1: a press or nothing slidable), its result,
  // and whether the slide was the scripted expert's act at that state.
  void observe(int slid, const StepResult& result, bool expert_act = false);
  // After the last step: the episode's counts go to its end's entry.
  void end(EpisodeEnd end);
  const StepTally& tally() const { return tally_; }

 private:
  StepTallyConfig config_;
  StepTally tally_;
  StepCounts episode_;
  TaskStatus before_;
  int previous_slid_ = -1;
  std::vector<int> slides_;  // per object, in this episode
};

// m: the sum over targets not graspable of goal_distance.
double target_potential(const TaskStatus& status);

}  // namespace flatslide
