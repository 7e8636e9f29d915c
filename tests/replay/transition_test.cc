#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flatslide/transition.h"
#include "replay_test_util.h"

namespace flatslide {
namespace {

using testing::make_transition;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(TransitionValidateTest, AcceptsAWellFormedTransition) {
  EXPECT_EQ(validate(make_transition(/*episode_id=*/1, /*objects=*/3)), "");
}

TEST(TransitionValidateTest, RejectsNaNAndNamesTheField) {
  Transition t = make_transition(1, 2);
  t.next.objects[1].pose.y = kNaN;
  EXPECT_EQ(validate(t), "next.objects[1].pose.y is nan");
  t = make_transition(1);
  t.state.objects[0].tilt = kNaN;
  EXPECT_EQ(validate(t), "state.objects[0].tilt is nan");
  t = make_transition(1);
  t.action.chosen.angle = kNaN;
  EXPECT_EQ(validate(t), "action.chosen.angle is nan");
}

TEST(TransitionValidateTest, RejectsNonFiniteRewards) {
  Transition t = make_transition(1);
  t.reward.total = kInf;
  EXPECT_EQ(validate(t), "reward.total is inf");
  t = make_transition(1);
  t.n_step_return = -kInf;
  EXPECT_EQ(validate(t), "n_step_return is -inf");
  t = make_transition(1);
  t.reward.fall = kNaN;
  EXPECT_EQ(validate(t), "reward.fall is nan");
  t = make_transition(1);
  t.reward.shaping = kInf;
  EXPECT_EQ(validate(t), "reward.shaping is inf");
}

TEST(TransitionValidateTest, RejectsAnObjectIndexOutOfRange) {
  Transition t = make_transition(1, 2);
  t.action.chosen.object = 2;
  EXPECT_EQ(validate(t), "action.chosen.object 2 is outside [0, 2)");
  t.action.chosen.object = -1;
  EXPECT_EQ(validate(t), "action.chosen.object -1 is outside [0, 2)");
}

TEST(TransitionValidateTest, RejectsZeroOrTooManyObjects) {
  Transition t = make_transition(1);
  t.state.objects.clear();
  EXPECT_EQ(validate(t), "state has 0 objects (1 to 32 allowed)");
  t = make_transition(1, kMaxObjects + 1);
  EXPECT_EQ(validate(t), "state has 33 objects (1 to 32 allowed)");
  EXPECT_EQ(validate(make_transition(1, kMaxObjects)), "");
}

TEST(TransitionValidateTest, RejectsStatesThatDisagree) {
  Transition t = make_transition(1, 2);
  t.next.objects.pop_back();
  EXPECT_EQ(validate(t), "next has 1 objects, state 2");
  t = make_transition(1, 2);
  t.next.objects[1].target = true;
  EXPECT_EQ(validate(t), "next.objects[1] has another shape or target flag than state's");
}

TEST(TransitionValidateTest, RejectsUnknownShapeKindsAndBadSizes) {
  Transition t = make_transition(1);
  t.state.objects[0].shape.kind = static_cast<ShapeKind>(99);
  EXPECT_EQ(validate(t), "state.objects[0].shape.kind 99 is no shape");
  t = make_transition(1);
  t.state.objects[0].shape.thickness = 0;
  EXPECT_EQ(validate(t), "state.objects[0].shape.thickness 0.000000 is not positive");
}

TEST(TransitionValidateTest, RejectsInconsistentEndFlags) {
  Transition t = make_transition(1);
  t.terminal = true;  // discount still 0.95
  EXPECT_EQ(validate(t), "discount 0.950000 with terminal set (must be 0)");
  t.discount = 0;
  t.truncated = true;
  EXPECT_EQ(validate(t), "terminal and truncated are both set");
  t = make_transition(1);
  t.n_steps = 0;
  EXPECT_EQ(validate(t), "n_steps 0 is below 1");
}

// operator== is the oracle of the round-trip tests: each field, changed
// alone, must make two transitions differ.
TEST(TransitionEqualityTest, EveryFieldCounts) {
  using Change = void (*)(Transition&);
  const Change changes[] = {
      [](Transition& t) { t.state.table.size_x += 0.01; },
      [](Transition& t) { t.state.table.size_y += 0.01; },
      [](Transition& t) { t.state.table.graspable[2] = !t.state.table.graspable[2]; },
      [](Transition& t) { t.state.objects.pop_back(); },
      [](Transition& t) { t.state.objects[0].shape.kind = ShapeKind::kDisc; },
      [](Transition& t) { t.state.objects[0].shape.size_a += 0.01; },
      [](Transition& t) { t.state.objects[0].shape.size_b += 0.01; },
      [](Transition& t) { t.state.objects[0].shape.thickness += 0.001; },
      [](Transition& t) { t.state.objects[1].pose.x += 0.01; },
      [](Transition& t) { t.state.objects[1].pose.y += 0.01; },
      [](Transition& t) { t.state.objects[1].pose.yaw += 0.01; },
      [](Transition& t) { t.state.objects[1].z += 0.01; },
      [](Transition& t) { t.state.objects[1].tilt += 0.01; },
      [](Transition& t) { t.state.objects[1].fell = !t.state.objects[1].fell; },
      [](Transition& t) { t.state.objects[1].target = !t.state.objects[1].target; },
      [](Transition& t) { t.next.table.size_x += 0.01; },
      [](Transition& t) { t.next.objects[0].pose.x += 0.01; },
      [](Transition& t) { t.next.objects[0].fell = !t.next.objects[0].fell; },
      [](Transition& t) { t.action.chosen.object = 0; },
      [](Transition& t) { t.action.chosen.distance += 0.01; },
      [](Transition& t) { t.action.chosen.angle += 0.01; },
      [](Transition& t) { t.action.executed_distance += 0.01; },
      [](Transition& t) { t.action.executed = false; },
      [](Transition& t) { t.action.is_press = false; },
      [](Transition& t) { t.action.press.point.x += 0.01; },
      [](Transition& t) { t.action.press.point.y += 0.01; },
      [](Transition& t) { t.action.press.distance += 0.01; },
      [](Transition& t) { t.action.press.angle += 0.01; },
      [](Transition& t) { t.reward.total += 1; },
      [](Transition& t) { t.reward.sparse += 1; },
      [](Transition& t) { t.reward.fall += 1; },
      [](Transition& t) { t.reward.shaping += 1; },
      [](Transition& t) { t.reward.extra += 1; },
      [](Transition& t) { t.reward.newly_graspable += 1; },
      [](Transition& t) { t.n_steps += 1; },
      [](Transition& t) { t.n_step_return += 1; },
      [](Transition& t) { t.discount /= 2; },
      [](Transition& t) { t.terminal = true; },
      [](Transition& t) { t.truncated = false; },
      [](Transition& t) { t.episode_id += 1; },
      [](Transition& t) { t.step += 1; },
      [](Transition& t) { t.actor_id += 1; },
      [](Transition& t) { t.from_demo_state = false; },
  };
  const Transition base = testing::every_field_transition();
  EXPECT_TRUE(base == testing::every_field_transition());
  for (std::size_t i = 0; i < std::size(changes); ++i) {
    Transition changed = base;
    changes[i](changed);
    EXPECT_FALSE(changed == base) << "change " << i;
  }
}

TEST(StateRecordTest, MakeStateAndBackKeepShapesPosesAndFlags) {
  Scene scene;
  scene.table.size_x = 0.5;
  ObjectSpec a;
  a.shape = {ShapeKind::kDisc, 0.05, 0.05, 0.012};
  a.target = true;
  scene.objects = {a, ObjectSpec{}};
  const std::vector<ObjectState> at = {{{0.1, 0.02, 0.3}, 0.006, 0.01, false},
                                       {{-0.3, 0.0, 1.0}, -0.2, 1.2, true}};
  const StateRecord s = make_state(scene, at);
  EXPECT_EQ(s.table.size_x, 0.5);
  EXPECT_EQ(s.objects[0].shape.kind, ShapeKind::kDisc);
  EXPECT_TRUE(s.objects[0].target);
  EXPECT_TRUE(s.objects[1].fell);
  const Scene back = to_scene(s);
  EXPECT_EQ(back.objects[0].pose.yaw, 0.3);
  EXPECT_EQ(back.objects[1].shape.size_a, ObjectSpec{}.shape.size_a);
  const std::vector<ObjectState> st = states(s);
  EXPECT_EQ(st[1].pose.x, -0.3);
  EXPECT_EQ(st[1].z, -0.2);
  EXPECT_TRUE(st[1].fell);
  EXPECT_THROW(make_state(scene, {at[0]}), std::invalid_argument);
}

TEST(StateRecordTest, ApproxBytesGrowsWithTheObjectCounts) {
  const Transition t = make_transition(1, 3);
  EXPECT_EQ(approx_bytes(t), sizeof(Transition) + 6 * sizeof(ObjectRecord));
  EXPECT_EQ(approx_bytes(make_transition(1, kMaxObjects)), max_transition_bytes());
}

}  // namespace
}  // namespace flatslide
