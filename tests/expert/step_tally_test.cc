// StepTallier on hand-made step results: each count is seen to move for the
// step it names and only for it.
#include <gtest/gtest.h>

#include "flatslide/step_tally.h"

namespace flatslide {
namespace {

// Object 0 a target (goal distance d0, graspable g0), object 1 an obstacle.
TaskStatus status(double d0, bool g0) {
  TaskStatus s;
  s.objects.resize(2);
  s.objects[0].target = true;
  s.objects[0].goal_distance = d0;
  s.objects[0].graspable = g0;
  s.objects[1].goal_distance = 0.5;  // not a target: never counts
  return s;
}

StepResult step(double d0, bool g0, double executed_m = 0.05) {
  StepResult r;
  r.primitive.executed = true;
  r.primitive.executed_distance = executed_m;
  r.status = status(d0, g0);
  return r;
}

TEST(StepTally, TargetPotentialSumsTheGoalDistancesOfTargetsNotGraspable) {
  EXPECT_DOUBLE_EQ(target_potential(status(0.2, false)), 0.2);
  EXPECT_DOUBLE_EQ(target_potential(status(0.2, true)), 0.0);
}

TEST(StepTally, ProgressAndRepeatsAreCountedByEpisodeEnd) {
  StepTallier t;
  t.begin(status(0.30, false));
  t.observe(0, step(0.20, false));           // progress
  t.observe(0, step(0.1995, false));         // 0.5 mm: no progress, same object again
  t.observe(1, step(0.1995, false));         // obstacle, first time: no progress
  t.observe(1, step(0.1995, false));         // obstacle again, same object, no progress
  t.end(EpisodeEnd::kStepLimit);
  const StepCounts& c = t.tally().of(EpisodeEnd::kStepLimit);
  EXPECT_EQ(c.episodes, 1);
  EXPECT_EQ(c.steps, 4);
  EXPECT_EQ(c.no_progress, 3);
  EXPECT_EQ(c.repeat_no_progress, 2);
  EXPECT_EQ(c.obstacle_again, 1);
  EXPECT_EQ(c.graspable_target, 0);
  EXPECT_EQ(t.tally().of(EpisodeEnd::kSuccess).steps, 0);
}

TEST(StepTally, AGraspableTargetSlidAndABecomingGraspableAreTold) {
  StepTallier t;
  t.begin(status(0.05, false));
  t.observe(0, step(0.05, true));  // became graspable: progress though the distance stayed
  t.observe(0, step(0.0, true));   // slid while graspable
  t.end(EpisodeEnd::kSuccess);
  const StepCounts& c = t.tally().of(EpisodeEnd::kSuccess);
  EXPECT_EQ(c.no_progress, 1);  // the second step (potential 0 before and after)
  EXPECT_EQ(c.graspable_target, 1);
  EXPECT_EQ(c.repeat_no_progress, 1);
}

TEST(StepTally, ClippedShortAndRejectedDragsAreCountedApart) {
  StepTallier t({/*short_m=*/0.003, /*progress_m=*/0.001});
  t.begin(status(0.3, false));
  StepResult guard = step(0.25, false);
  guard.primitive.clipped = guard.primitive.table_clipped = true;
  StepResult shove = step(0.2, false, /*executed_m=*/0.002);
  shove.primitive.clipped = shove.primitive.shove_clipped = true;
  StepResult reach = step(0.15, false);
  reach.primitive.clipped = true;
  StepResult rejected = step(0.15, false, 0.0);
  rejected.primitive.executed = false;
  for (const StepResult* r : {&guard, &shove, &reach, &rejected}) t.observe(0, *r);
  t.observe(-1, step(0.1, false));  // a press: no object, progress
  t.end(EpisodeEnd::kFell);
  const StepCounts& c = t.tally().of(EpisodeEnd::kFell);
  EXPECT_EQ(c.guard_clipped, 2);
  EXPECT_EQ(c.reach_clipped, 1);
  EXPECT_EQ(c.short_drags, 1);
  EXPECT_EQ(c.rejected, 1);
  EXPECT_EQ(c.no_progress, 1);  // the rejected step
  EXPECT_EQ(c.repeat_no_progress, 1);
}

TEST(StepTally, TheExpertsActsAreCountedWhereTheCallerSaysSo) {
  StepTallier t;
  t.begin(status(0.3, false));
  t.observe(0, step(0.2, false), /*expert_act=*/true);
  t.observe(1, step(0.2, false));
  t.observe(0, step(0.1, false), /*expert_act=*/true);
  t.end(EpisodeEnd::kSuccess);
  EXPECT_EQ(t.tally().of(EpisodeEnd::kSuccess).expert_act, 2);
  EXPECT_EQ(t.tally().of(EpisodeEnd::kSuccess).steps, 3);
}

TEST(StepTally, EpisodesOfOneEndAddUp) {
  StepTallier t;
  for (int e = 0; e < 3; ++e) {
    t.begin(status(0.3, false));
    t.observe(1, step(0.3, false));
    t.observe(1, step(0.3, false));
    t.end(EpisodeEnd::kStepLimit);
  }
  const StepCounts& c = t.tally().of(EpisodeEnd::kStepLimit);
  EXPECT_EQ(c.episodes, 3);
  EXPECT_EQ(c.steps, 6);
  EXPECT_EQ(c.obstacle_again, 3);  // counted per episode: the first slide of each is new
}

}  // namespace
}  // namespace flatslide
