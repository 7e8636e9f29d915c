// validate() of the control messages (Command, StatusReport, EvalReport) and
// the weights checksum fnv1a64.
//
// Coverage: every `return` of a sentence in these three validate()s of
// common/protocol/src/protocol.cc (grep -n return, and too_long) has a row
// below, in source order; each condition joined by || has its own row, and
// the accepted boundaries have rows with an empty error.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/protocol.h"
#include "mutation_table.h"

namespace flatslide::protocol {
namespace {

using flatslide::testing::expect_rows;
using flatslide::testing::kInf;
using flatslide::testing::kNaN;
using flatslide::testing::MutationRow;

const auto check = [](const auto& m) { return validate(m); };

TEST(ProtocolValidateTest, CommandRejectsEachBadFieldOnce) {
  Command valid;
  valid.kind = Command::Kind::kCheckpoint;
  valid.id = 3;
  valid.directory = "/tmp/run/ckpt-3";
  using Row = MutationRow<Command>;
  const std::vector<Row> rows = {
      {"kind 2", [](auto& m) { m.kind = static_cast<Command::Kind>(2); },
       "kind 2 is no Command::Kind"},
      {"directory kMaxText + 1", [](auto& m) { m.directory = std::string(kMaxText + 1, 'd'); },
       "directory has 4097 entries (at most 4096 allowed)"},
      {"checkpoint without a directory", [](auto& m) { m.directory.clear(); },
       "directory is empty for a checkpoint"},
      {"stop without a directory: accepted",
       [](auto& m) { m.kind = Command::Kind::kStop; m.directory.clear(); }, ""},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, StatusReportRejectsEachBadFieldOnce) {
  StatusReport valid;
  valid.process = "learner";
  valid.uptime_s = 12.5;
  valid.values = {{"updates", 100}, {"loss", 0.25}};
  valid.note = "running";
  using Row = MutationRow<StatusReport>;
  const std::vector<Row> rows = {
      {"process empty", [](auto& m) { m.process.clear(); }, "process is empty or too long"},
      {"process of 65 characters", [](auto& m) { m.process = std::string(65, 'p'); },
       "process is empty or too long"},
      {"process of 64 characters: accepted", [](auto& m) { m.process = std::string(64, 'p'); }, ""},
      {"uptime_s -1", [](auto& m) { m.uptime_s = -1; }, "uptime_s is negative or not finite"},
      {"uptime_s NaN", [](auto& m) { m.uptime_s = kNaN; }, "uptime_s is negative or not finite"},
      {"uptime_s inf", [](auto& m) { m.uptime_s = kInf; }, "uptime_s is negative or not finite"},
      {"kMaxStatusValues + 1 values",
       [](auto& m) { m.values.assign(kMaxStatusValues + 1, {"v", 1.0}); },
       "values has 65 entries (at most 64 allowed)"},
      {"kMaxStatusValues values: accepted",
       [](auto& m) { m.values.assign(kMaxStatusValues, {"v", 1.0}); }, ""},
      {"a value without a name", [](auto& m) { m.values[1].first.clear(); },
       "values[1] name is empty or too long"},
      {"a value name of 65 characters", [](auto& m) { m.values[0].first = std::string(65, 'n'); },
       "values[0] name is empty or too long"},
      {"a value NaN", [](auto& m) { m.values[1].second = kNaN; }, "values[1] (loss) is not finite"},
      {"note kMaxText + 1", [](auto& m) { m.note = std::string(kMaxText + 1, 'n'); },
       "note has 4097 entries (at most 4096 allowed)"},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, EvalReportRejectsEachBadFieldOnce) {
  EvalReport valid;
  valid.weights_version = 5;
  valid.learner_updates = 1000;
  valid.suite = "r3";
  valid.episodes = 20;
  valid.success_rate = 0.75;
  valid.mean_actions = 6.5;
  valid.falls = 2;
  using Row = MutationRow<EvalReport>;
  const std::vector<Row> rows = {
      {"suite empty", [](auto& m) { m.suite.clear(); }, "suite is empty or too long"},
      {"suite of 257 characters", [](auto& m) { m.suite = std::string(257, 's'); },
       "suite is empty or too long"},
      {"episodes 0", [](auto& m) { m.episodes = 0; }, "episodes 0 is below 1"},
      {"success_rate 1.5", [](auto& m) { m.success_rate = 1.5; }, "success_rate is outside [0, 1]"},
      {"success_rate NaN", [](auto& m) { m.success_rate = kNaN; }, "success_rate is outside [0, 1]"},
      {"success_rate 0: accepted", [](auto& m) { m.success_rate = 0; }, ""},
      {"success_rate 1: accepted", [](auto& m) { m.success_rate = 1; }, ""},
      {"mean_actions -1", [](auto& m) { m.mean_actions = -1; },
       "mean_actions is negative or not finite"},
      {"mean_actions inf", [](auto& m) { m.mean_actions = kInf; },
       "mean_actions is negative or not finite"},
      {"falls -1", [](auto& m) { m.falls = -1; }, "falls is outside [0, episodes]"},
      {"more falls than episodes", [](auto& m) { m.falls = 21; }, "falls is outside [0, episodes]"},
      {"every episode fell: accepted", [](auto& m) { m.falls = 20; }, ""},
      {"learner_updates -1", [](auto& m) { m.learner_updates = -1; }, "learner_updates is negative"},
  };
  expect_rows(valid, rows, check);
}

struct FnvRow {
  std::string name;
  std::string bytes;
  uint64_t hash;
};

TEST(ProtocolChecksumTest, Fnv1a64MatchesThePublishedTestVectors) {
  // The FNV-1a 64-bit reference values (offset basis for no bytes).
  const std::vector<FnvRow> rows = {
      {"no bytes: the offset basis", "", 0xcbf29ce484222325ull},
      {"\"a\"", "a", 0xaf63dc4c8601ec8cull},
      {"\"foobar\"", "foobar", 0x85944171f73967e8ull},
      {"a zero byte is hashed, not a terminator", std::string(1, '\0'), 0xaf63bd4c8601b7dfull},
  };
  for (const FnvRow& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(fnv1a64(row.bytes), row.hash);
  }
}

}  // namespace
}  // namespace flatslide::protocol
