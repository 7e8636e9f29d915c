// The shape of every validate() table here: a valid message, one mutation
// per row, and the substring the error must contain ("" when the mutated
// message must still be accepted).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "flatslide/transition.h"

namespace flatslide::testing {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename M>
struct MutationRow {
  std::string name;
  std::function<void(M&)> mutate;
  std::string error;  // a substring of validate()'s sentence; "" means accepted
};

// Checks `valid` is accepted, then each row's mutation of a fresh copy.
// `check` is the validate() overload under test.
template <typename M, typename Check>
void expect_rows(const M& valid, const std::vector<MutationRow<M>>& rows, Check check) {
  ASSERT_EQ(check(valid), "") << "the unmutated message";
  for (const MutationRow<M>& row : rows) {
    SCOPED_TRACE(row.name);
    M m = valid;
    row.mutate(m);
    const std::string got = check(m);
    if (row.error.empty()) {
      EXPECT_EQ(got, "");
    } else {
      EXPECT_NE(got.find(row.error), std::string::npos)
          << "error: \"" << got << "\"\nwanted a part: \"" << row.error << "\"";
    }
  }
}

// A valid 1-step transition of `objects` rectangles on the default table;
// object 0 is the target and moves 2 cm.
inline Transition valid_transition(int objects = 2) {
  Transition t;
  for (int i = 0; i < objects; ++i) {
    ObjectRecord o;
    o.shape = {ShapeKind::kRectangle, 0.06, 0.05, 0.015};
    o.pose = {-0.15 + 0.08 * i, 0.02, 0.1};
    o.z = 0.0075;
    o.target = i == 0;
    t.state.objects.push_back(o);
  }
  t.next = t.state;
  t.next.objects[0].pose.x += 0.02;
  t.action.chosen = {0, 0.02, 0.0};
  t.action.executed_distance = 0.02;
  t.action.executed = true;
  t.reward.total = -1;
  t.reward.sparse = -1;
  t.n_step_return = -1;
  t.discount = 0.95;
  t.episode_id = 7;
  t.step = 3;
  t.actor_id = 1;
  return t;
}

}  // namespace flatslide::testing
