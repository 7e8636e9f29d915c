// validate(Transition) and validate(StateRecord) of common/replay, the gate
// every transition passes before a replay stores it.
//
// Coverage: every `return` of a sentence in common/replay/src/validate.cc
// (check_shape, check_object, check_state, check_same_objects, check_action,
// check_returns, validate) has a row below, in source order; the loops over
// named fields have a row per field, each condition joined by || has its
// own row, and the accepted boundaries have rows with an empty error.
// tests/replay/transition_test.cc checks some of the same sentences whole;
// this table is the complete list.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flatslide/transition.h"
#include "mutation_table.h"

namespace flatslide {
namespace {

using testing::expect_rows;
using testing::kInf;
using testing::kNaN;
using testing::MutationRow;
using testing::valid_transition;

const auto check = [](const auto& m) { return validate(m); };
using Row = MutationRow<Transition>;

TEST(TransitionValidateTableTest, RejectsEachBadShapeObjectAndStateFieldOnce) {
  const std::vector<Row> rows = {
      // check_shape
      {"shape kind -1", [](auto& t) { t.state.objects[0].shape.kind = static_cast<ShapeKind>(-1); },
       "state.objects[0].shape.kind -1 is no shape"},
      {"shape kind 7, one past the last",
       [](auto& t) { t.state.objects[1].shape.kind = static_cast<ShapeKind>(7); },
       "state.objects[1].shape.kind 7 is no shape"},
      {"size_a NaN", [](auto& t) { t.state.objects[0].shape.size_a = kNaN; },
       "state.objects[0].shape.size_a is nan"},
      {"size_a 0", [](auto& t) { t.state.objects[0].shape.size_a = 0; },
       "state.objects[0].shape.size_a 0.000000 is not positive"},
      {"size_b inf", [](auto& t) { t.state.objects[0].shape.size_b = kInf; },
       "state.objects[0].shape.size_b is inf"},
      {"size_b -0.01", [](auto& t) { t.state.objects[0].shape.size_b = -0.01; },
       "state.objects[0].shape.size_b -0.010000 is not positive"},
      {"thickness -inf", [](auto& t) { t.state.objects[0].shape.thickness = -kInf; },
       "state.objects[0].shape.thickness is -inf"},
      {"thickness 0", [](auto& t) { t.state.objects[0].shape.thickness = 0; },
       "state.objects[0].shape.thickness 0.000000 is not positive"},
      // check_object
      {"pose.x NaN", [](auto& t) { t.state.objects[1].pose.x = kNaN; },
       "state.objects[1].pose.x is nan"},
      {"pose.y NaN", [](auto& t) { t.next.objects[1].pose.y = kNaN; },
       "next.objects[1].pose.y is nan"},
      {"pose.yaw inf", [](auto& t) { t.state.objects[0].pose.yaw = kInf; },
       "state.objects[0].pose.yaw is inf"},
      {"z NaN", [](auto& t) { t.state.objects[0].z = kNaN; }, "state.objects[0].z is nan"},
      {"tilt NaN", [](auto& t) { t.next.objects[0].tilt = kNaN; }, "next.objects[0].tilt is nan"},
      // check_state, for state and for next
      {"state without objects", [](auto& t) { t.state.objects.clear(); },
       "state has 0 objects (1 to 32 allowed)"},
      {"next without objects", [](auto& t) { t.next.objects.clear(); },
       "next has 0 objects (1 to 32 allowed)"},
      {"kMaxObjects + 1 objects", [](auto& t) { t = valid_transition(kMaxObjects + 1); },
       "state has 33 objects (1 to 32 allowed)"},
      {"kMaxObjects objects: accepted", [](auto& t) { t = valid_transition(kMaxObjects); }, ""},
      {"table size_x NaN", [](auto& t) { t.state.table.size_x = kNaN; },
       "state.table size nan x 0.320000 is not finite and positive"},
      {"table size_y inf", [](auto& t) { t.state.table.size_y = kInf; },
       "state.table size 0.400000 x inf is not finite and positive"},
      {"table size_x 0", [](auto& t) { t.state.table.size_x = 0; },
       "state.table size 0.000000 x 0.320000 is not finite and positive"},
      {"next table size_y -0.32", [](auto& t) { t.next.table.size_y = -0.32; },
       "next.table size 0.400000 x -0.320000 is not finite and positive"},
  };
  expect_rows(valid_transition(), rows, check);
}

TEST(TransitionValidateTableTest, RejectsANextStateOfOtherObjectsOrAnotherTable) {
  const std::vector<Row> rows = {
      {"next has an object less", [](auto& t) { t.next.objects.pop_back(); },
       "next has 1 objects, state 2"},
      {"next shape kind differs",
       [](auto& t) { t.next.objects[1].shape.kind = ShapeKind::kDisc; },
       "next.objects[1] has another shape or target flag than state's"},
      {"next size_a differs", [](auto& t) { t.next.objects[0].shape.size_a = 0.07; },
       "next.objects[0] has another shape or target flag than state's"},
      {"next size_b differs", [](auto& t) { t.next.objects[0].shape.size_b = 0.07; },
       "next.objects[0] has another shape or target flag than state's"},
      {"next thickness differs", [](auto& t) { t.next.objects[0].shape.thickness = 0.02; },
       "next.objects[0] has another shape or target flag than state's"},
      {"next target flag differs", [](auto& t) { t.next.objects[1].target = true; },
       "next.objects[1] has another shape or target flag than state's"},
      {"next poses and fell flags differ: accepted",
       [](auto& t) { t.next.objects[1].pose = {0.1, -0.1, 2.0}; t.next.objects[1].fell = true; },
       ""},
      {"next table size_x differs", [](auto& t) { t.next.table.size_x = 0.5; },
       "next.table differs from state.table"},
      {"next table size_y differs", [](auto& t) { t.next.table.size_y = 0.5; },
       "next.table differs from state.table"},
      {"next table graspable edges differ", [](auto& t) { t.next.table.graspable[0] = true; },
       "next.table differs from state.table"},
  };
  expect_rows(valid_transition(), rows, check);
}

TEST(TransitionValidateTableTest, RejectsEachBadActionReturnAndIndexFieldOnce) {
  const std::vector<Row> rows = {
      // check_action: a slide picks one of the objects, a press may hit none.
      {"slide object -1", [](auto& t) { t.action.chosen.object = -1; },
       "action.chosen.object -1 is outside [0, 2)"},
      {"slide object 2 of 2", [](auto& t) { t.action.chosen.object = 2; },
       "action.chosen.object 2 is outside [0, 2)"},
      {"press on no object (-1): accepted",
       [](auto& t) { t.action.is_press = true; t.action.chosen.object = -1; }, ""},
      {"press object -2", [](auto& t) { t.action.is_press = true; t.action.chosen.object = -2; },
       "action.chosen.object -2 is outside [-1, 2)"},
      {"press object 2 of 2", [](auto& t) { t.action.is_press = true; t.action.chosen.object = 2; },
       "action.chosen.object 2 is outside [-1, 2)"},
      {"chosen.distance NaN", [](auto& t) { t.action.chosen.distance = kNaN; },
       "action.chosen.distance is nan"},
      {"chosen.angle inf", [](auto& t) { t.action.chosen.angle = kInf; },
       "action.chosen.angle is inf"},
      {"executed_distance NaN", [](auto& t) { t.action.executed_distance = kNaN; },
       "action.executed_distance is nan"},
      {"press.point.x NaN", [](auto& t) { t.action.press.point.x = kNaN; },
       "action.press.point.x is nan"},
      {"press.point.y NaN", [](auto& t) { t.action.press.point.y = kNaN; },
       "action.press.point.y is nan"},
      {"press.distance inf", [](auto& t) { t.action.press.distance = kInf; },
       "action.press.distance is inf"},
      {"press.angle NaN", [](auto& t) { t.action.press.angle = kNaN; }, "action.press.angle is nan"},
      // check_returns
      {"reward.total inf", [](auto& t) { t.reward.total = kInf; }, "reward.total is inf"},
      {"reward.sparse NaN", [](auto& t) { t.reward.sparse = kNaN; }, "reward.sparse is nan"},
      {"reward.extra NaN", [](auto& t) { t.reward.extra = kNaN; }, "reward.extra is nan"},
      {"n_step_return -inf", [](auto& t) { t.n_step_return = -kInf; }, "n_step_return is -inf"},
      {"discount NaN", [](auto& t) { t.discount = kNaN; }, "discount is nan"},
      {"n_steps 0", [](auto& t) { t.n_steps = 0; }, "n_steps 0 is below 1"},
      {"discount -0.5", [](auto& t) { t.discount = -0.5; }, "discount -0.500000 is outside [0, 1]"},
      {"discount 1.5", [](auto& t) { t.discount = 1.5; }, "discount 1.500000 is outside [0, 1]"},
      {"discount 1: accepted", [](auto& t) { t.discount = 1; }, ""},
      {"terminal with discount 0.95", [](auto& t) { t.terminal = true; },
       "discount 0.950000 with terminal set (must be 0)"},
      {"terminal with discount 0: accepted", [](auto& t) { t.terminal = true; t.discount = 0; }, ""},
      {"truncated with discount 0.95: accepted", [](auto& t) { t.truncated = true; }, ""},
      {"terminal and truncated",
       [](auto& t) { t.terminal = true; t.truncated = true; t.discount = 0; },
       "terminal and truncated are both set"},
      // validate
      {"step -1", [](auto& t) { t.step = -1; }, "step -1 is negative"},
      {"actor_id -1", [](auto& t) { t.actor_id = -1; }, "actor_id -1 is negative"},
  };
  expect_rows(valid_transition(), rows, check);
}

TEST(TransitionValidateTableTest, StateRecordIsCheckedLikeATransitionsState) {
  using StateRow = MutationRow<StateRecord>;
  const std::vector<StateRow> rows = {
      {"no objects", [](auto& s) { s.objects.clear(); }, "state has 0 objects (1 to 32 allowed)"},
      {"a table of width 0", [](auto& s) { s.table.size_x = 0; },
       "state.table size 0.000000 x 0.320000 is not finite and positive"},
      {"an object with NaN yaw", [](auto& s) { s.objects[1].pose.yaw = kNaN; },
       "state.objects[1].pose.yaw is nan"},
  };
  expect_rows(valid_transition().state, rows, check);
}

}  // namespace
}  // namespace flatslide
