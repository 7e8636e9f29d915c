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
#include "../replay/replay_test_util.h"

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

// A valid 1-step transition of `objects` rectangles on the default table
// (the replay tests' make_transition); object 0 is the target and moves 2 cm.
inline Transition valid_transition(int objects = 2) {
  Transition t = make_transition(/*episode_id=*/7, objects);
  t.step = 3;
  t.actor_id = 1;
  return t;
}

}  // namespace flatslide::testing
