#include <gtest/gtest.h>

#include "flatslide/simulator.h"
#include "sim_fixtures.h"

namespace flatslide {
namespace {

using testing::three_object_scene;

void run_actions(Simulator& sim) {
  sim.slide({1, 0.08, 0.5});
  sim.slide({0, 0.12, 0.0});
  sim.slide({2, 0.06, -2.0});
}

TEST(DeterminismTest, SameSceneAndActionsGiveBitIdenticalStates) {
  Simulator a(SimConfig{}, three_object_scene());
  Simulator b(SimConfig{}, three_object_scene());
  run_actions(a);
  run_actions(b);
  EXPECT_EQ(a.save().qpos, b.save().qpos);
  EXPECT_EQ(a.save().qvel, b.save().qvel);
  EXPECT_EQ(a.time(), b.time());
}

TEST(SaveRestoreTest, RestoredStateContinuesBitForBit) {
  Simulator original(SimConfig{}, three_object_scene());
  original.slide({0, 0.05, 1.0});
  const SimState saved = original.save();
  run_actions(original);

  Simulator restored(SimConfig{}, saved);
  EXPECT_EQ(restored.save().qpos, saved.qpos);
  run_actions(restored);
  EXPECT_EQ(restored.save().qpos, original.save().qpos);
  EXPECT_EQ(restored.save().qvel, original.save().qvel);
}

TEST(SaveRestoreTest, RestoreIntoTheSameSimulatorRewindsIt) {
  Simulator sim(SimConfig{}, three_object_scene());
  const SimState start = sim.save();
  run_actions(sim);
  const SimState end = sim.save();
  sim.restore(start);
  run_actions(sim);
  EXPECT_EQ(sim.save().qpos, end.qpos);
}

TEST(SaveRestoreTest, MismatchedStateIsRefused) {
  Simulator sim(SimConfig{}, three_object_scene());
  SimState s = sim.save();
  s.qpos.pop_back();
  EXPECT_THROW(sim.restore(s), std::invalid_argument);
}

TEST(SleepTest, FarObjectsStayExactlyWhereTheyWere) {
  Simulator sim(SimConfig{}, three_object_scene());
  const ObjectState far_before = sim.object_states()[2];
  sim.slide({0, 0.05, 3.14159});  // away from the disc
  const ObjectState far_after = sim.object_states()[2];
  EXPECT_EQ(far_after.pose.x, far_before.pose.x);
  EXPECT_EQ(far_after.pose.y, far_before.pose.y);
}

}  // namespace
}  // namespace flatslide
