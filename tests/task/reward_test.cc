// RewardTracker on hand-made task statuses (the reward reads only the
// status fields target, graspable, goal_distance and the fell flags).
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "flatslide/reward.h"

namespace flatslide {
namespace {

// One object's status: target flag, graspable, goal distance (m).
struct Obj {
  bool target;
  bool graspable;
  double goal_distance;
};

TaskStatus status_of(const std::vector<Obj>& objs) {
  TaskStatus s;
  int targets = 0;
  bool all = true;
  for (const Obj& o : objs) {
    ObjectStatus os;
    os.target = o.target;
    os.graspable = o.graspable;
    os.goal_distance = o.goal_distance;
    s.objects.push_back(os);
    targets += o.target ? 1 : 0;
    all = all && (!o.target || o.graspable);
  }
  s.all_targets_graspable = targets > 0 && all;
  return s;
}

std::vector<ObjectState> still(size_t n) { return std::vector<ObjectState>(n); }

RewardConfig config(bool sparse, bool extra, double weight = 1.0) {
  RewardConfig c;
  c.sparse = sparse;
  c.extra = extra;
  c.extra_weight = weight;
  c.shaping_weight = 0;  // these tests look at the paper's terms alone
  return c;
}

// Three targets at 10 cm from their goals and one non-target.
const TaskStatus kStart = status_of(
    {{true, false, 0.10}, {true, false, 0.10}, {true, false, 0.10}, {false, false, 0.05}});
// Target 0 became graspable, target 1 moved closer, target 2 farther.
const TaskStatus kOneGraspable =
    status_of({{true, true, 0.0}, {true, false, 0.05}, {true, false, 0.12}, {false, false, 0.01}});

TEST(SparseReward, IsMinusOneWhenTheStepDoesNotSucceed) {
  RewardTracker tracker(kStart, still(4), config(true, false));
  const StepReward r = tracker.step(kStart, kStart, still(4));
  EXPECT_EQ(r.sparse, -1.0);
  EXPECT_EQ(r.total, -1.0);
}

TEST(SparseReward, IsZeroWhenEveryTargetIsGraspableAndNothingFell) {
  const TaskStatus done = status_of({{true, true, 0.0}, {false, false, 0.1}});
  const TaskStatus before = status_of({{true, false, 0.1}, {false, false, 0.1}});
  RewardTracker tracker(before, still(2), config(true, false));
  EXPECT_EQ(tracker.step(before, done, still(2)).total, 0.0);
  TaskStatus fell = done;
  fell.any_fell = true;
  EXPECT_EQ(tracker.step(before, fell, still(2)).sparse, -1.0);
}

TEST(SparseReward, IsZeroWhenDisabled) {
  RewardTracker tracker(kStart, still(4), config(false, false));
  EXPECT_EQ(tracker.step(kStart, kStart, still(4)).total, 0.0);
}

TEST(ExtraReward, CountsTheOtherTargetsThatMovedCloser) {
  RewardTracker tracker(kStart, still(4), config(true, true));
  const StepReward r = tracker.step(kStart, kOneGraspable, still(4));
  EXPECT_EQ(r.newly_graspable, 1);
  EXPECT_DOUBLE_EQ(r.extra, 0.5);  // n_t = 1 of n_0 = 2
  EXPECT_EQ(r.sparse, -1.0);       // two targets are still not graspable
  EXPECT_DOUBLE_EQ(r.total, -0.5);
}

TEST(ExtraReward, IsScaledByItsWeight) {
  RewardTracker tracker(kStart, still(4), config(true, true, /*weight=*/2.0));
  EXPECT_DOUBLE_EQ(tracker.step(kStart, kOneGraspable, still(4)).total, 0.0);
}

TEST(ExtraReward, IsPaidOnlyTheFirstTimeATargetBecomesGraspable) {
  RewardTracker tracker(kStart, still(4), config(true, true));
  EXPECT_DOUBLE_EQ(tracker.step(kStart, kOneGraspable, still(4)).extra, 0.5);
  const StepReward stays = tracker.step(kOneGraspable, kOneGraspable, still(4));
  EXPECT_EQ(stays.newly_graspable, 0);
  EXPECT_EQ(stays.extra, 0.0);
  // Target 0 drops out, then comes back: graspable anew, but not paid.
  const StepReward out = tracker.step(kOneGraspable, kStart, still(4));
  EXPECT_EQ(out.extra, 0.0);
  const StepReward back = tracker.step(kStart, kOneGraspable, still(4));
  EXPECT_EQ(back.newly_graspable, 1);
  EXPECT_EQ(back.extra, 0.0);
  EXPECT_EQ(back.total, -1.0);
}

TEST(ExtraReward, IsZeroWhenDisabled) {
  RewardTracker tracker(kStart, still(4), config(true, false));
  const StepReward r = tracker.step(kStart, kOneGraspable, still(4));
  EXPECT_EQ(r.newly_graspable, 1);
  EXPECT_EQ(r.extra, 0.0);
  EXPECT_EQ(r.total, -1.0);
}

TEST(ExtraReward, IsZeroWithoutOtherTargets) {
  const TaskStatus start = status_of({{true, false, 0.1}, {false, false, 0.1}});
  const TaskStatus done = status_of({{true, true, 0.0}, {false, false, 0.0}});
  RewardTracker tracker(start, still(2), config(true, true));
  const StepReward r = tracker.step(start, done, still(2));
  EXPECT_EQ(r.newly_graspable, 1);
  EXPECT_EQ(r.extra, 0.0);  // n_0 = 0
  EXPECT_EQ(r.total, 0.0);  // success
}

TEST(ExtraReward, SumsOverTargetsThatBecomeGraspableTogether) {
  // Targets 0 and 1 become graspable; for each, the other two include the
  // one that moved closer (the other new one, 0.10 -> 0.0) and target 2.
  const TaskStatus after =
      status_of({{true, true, 0.0}, {true, true, 0.0}, {true, false, 0.12}, {false, false, 0.0}});
  RewardTracker tracker(kStart, still(4), config(true, true));
  const StepReward r = tracker.step(kStart, after, still(4));
  EXPECT_EQ(r.newly_graspable, 2);
  EXPECT_DOUBLE_EQ(r.extra, 1.0);  // 1/2 + 1/2
}

TEST(ExtraReward, TargetGraspableAtEpisodeStartNeverPays) {
  TaskStatus start = kOneGraspable;
  RewardTracker tracker(start, still(4), config(true, true));
  EXPECT_TRUE(tracker.has_paid(0));
  tracker.step(kOneGraspable, kStart, still(4));
  EXPECT_EQ(tracker.step(kStart, kOneGraspable, still(4)).extra, 0.0);
}

TEST(ExtraReward, FallenTargetDoesNotCountAsCloser) {
  std::vector<ObjectState> after = still(4);
  after[1].fell = true;  // target 1 "moved closer" by falling off
  RewardTracker tracker(kStart, still(4), config(true, true));
  EXPECT_EQ(tracker.step(kStart, kOneGraspable, after).extra, 0.0);
}

// The paper's literal reading: distances to T1's position after its step.
// Target 1 moved toward T1 while its own goal distance grew (0.10 -> 0.12);
// target 2 came closer by both readings.
TEST(ExtraReward, TowardT1CountsTheTargetsThatCameCloserToT1sGoalPosition) {
  std::vector<ObjectState> start = still(4), after = still(4);
  start[0].pose = {0.30, 0.0, 0};
  start[1].pose = {0.00, 0.0, 0};
  start[2].pose = {0.10, 0.0, 0};
  after[0].pose = {0.40, 0.0, 0};  // T1 slid to its goal: T_1g
  after[1].pose = {0.20, 0.0, 0};  // 0.40 -> 0.20 from T_1g
  after[2].pose = {0.25, 0.0, 0};  // 0.30 -> 0.15 from T_1g
  const TaskStatus next =
      status_of({{true, true, 0.0}, {true, false, 0.12}, {true, false, 0.05}, {false, false, 0.05}});
  RewardConfig c = config(true, true);
  c.extra_reading = ExtraReading::kTowardT1;
  RewardTracker literal(kStart, start, c);
  EXPECT_DOUBLE_EQ(literal.step(kStart, next, after).extra, 1.0);  // targets 1 and 2
  RewardTracker ours(kStart, start, config(true, true));
  EXPECT_DOUBLE_EQ(ours.step(kStart, next, after).extra, 0.5);     // target 2 alone
  after[1].fell = true;  // the literal reading counts a fallen target too
  RewardTracker fallen(kStart, start, c);
  EXPECT_DOUBLE_EQ(fallen.step(kStart, next, after).extra, 1.0);
}

TEST(RewardTracker, RecordsStartPositions) {
  std::vector<ObjectState> states = still(4);
  states[2].pose = {0.05, -0.02, 0.3};
  RewardTracker tracker(kStart, states, config(true, true));
  EXPECT_EQ(tracker.start_positions()[2].x, 0.05);
  EXPECT_EQ(tracker.start_positions()[2].y, -0.02);
}

TEST(RewardTracker, MismatchedSizesThrow) {
  EXPECT_THROW(RewardTracker(kStart, still(3), config(true, true)), std::invalid_argument);
  RewardTracker tracker(kStart, still(4), config(true, true));
  EXPECT_THROW(tracker.step(kStart, kOneGraspable, still(2)), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {

TEST(FallPenalty, IsPaidOnceOnTheStepSomethingFalls) {
  const TaskStatus before = status_of({{true, false, 0.1}, {false, false, 0.1}});
  TaskStatus fell = before;
  fell.any_fell = true;
  RewardConfig c;
  c.extra = false;
  c.shaping_weight = 0;
  RewardTracker tracker(before, still(2), c);
  const StepReward r = tracker.step(before, fell, still(2));
  EXPECT_EQ(r.fall, -c.fall_penalty);
  EXPECT_EQ(r.total, -1.0 - c.fall_penalty);
  EXPECT_EQ(tracker.step(fell, fell, still(2)).fall, 0.0);  // already fallen before
}

TEST(Shaping, PaysTheDecreaseOfTargetGoalDistances) {
  const TaskStatus before = status_of({{true, false, 0.10}, {false, false, 0.30}});
  const TaskStatus after = status_of({{true, false, 0.04}, {false, false, 0.01}});
  RewardConfig c;
  c.extra = false;
  RewardTracker tracker(before, still(2), c);
  const StepReward r = tracker.step(before, after, still(2));
  EXPECT_NEAR(r.shaping, c.shaping_weight * 0.06, 1e-12);  // the non-target does not count
  EXPECT_NEAR(r.total, -1.0 + c.shaping_weight * 0.06, 1e-12);
}

TEST(Shaping, AFallenTargetCountsAsFarAway) {
  const TaskStatus before = status_of({{true, false, 0.02}});
  TaskStatus after = status_of({{true, false, 0.0}});
  after.objects[0].fell = true;
  after.any_fell = true;
  RewardConfig c;
  RewardTracker tracker(before, still(1), c);
  EXPECT_NEAR(tracker.step(before, after, still(1)).shaping,
              -c.shaping_weight * (c.shaping_cap - 0.02), 1e-12);
}

TEST(FallPenalty, IsOffAtZero) {
  const TaskStatus before = status_of({{true, false, 0.1}});
  TaskStatus fell = before;
  fell.any_fell = true;
  RewardConfig c;
  c.fall_penalty = 0;
  c.shaping_weight = 0;
  RewardTracker tracker(before, still(1), c);
  EXPECT_EQ(tracker.step(before, fell, still(1)).total, -1.0);
}

}  // namespace
}  // namespace flatslide
