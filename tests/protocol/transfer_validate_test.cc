// validate() of the messages that carry data: TransitionBatch, EpisodeResult,
// WeightsPacket, CurriculumBroadcast, SampleRequest, SampleReply.
//
// Coverage: every `return` of a sentence in common/protocol/src/protocol.cc
// (grep -n return, and the helpers finite, too_long, check_transitions,
// known_end, check_figures) has a row below, in source order; each condition
// joined by || has its own row, and the accepted boundaries have rows with
// an empty error. Transition fields themselves: transition_validate_test.cc.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flatslide/protocol.h"
#include "mutation_table.h"

namespace flatslide::protocol {
namespace {

using flatslide::testing::expect_rows;
using flatslide::testing::kInf;
using flatslide::testing::kNaN;
using flatslide::testing::MutationRow;
using flatslide::testing::valid_transition;

const auto check = [](const auto& m) { return validate(m); };

TEST(ProtocolValidateTest, TransitionBatchRejectsEachBadFieldOnce) {
  TransitionBatch valid;
  valid.actor_id = 2;
  valid.transitions = {valid_transition(), valid_transition()};
  using Row = MutationRow<TransitionBatch>;
  const std::vector<Row> rows = {
      {"no transitions", [](auto& m) { m.transitions.clear(); }, "transitions is empty"},
      {"kMaxBatchTransitions + 1",
       [](auto& m) { m.transitions.resize(kMaxBatchTransitions + 1, valid_transition()); },
       "transitions has 4097 entries (at most 4096 allowed)"},
      {"exactly kMaxBatchTransitions: accepted",
       [](auto& m) { m.transitions.resize(kMaxBatchTransitions, valid_transition()); }, ""},
      // The index comes first, then validate(Transition)'s sentence.
      {"an invalid second transition",
       [](auto& m) { m.transitions[1].n_steps = 0; }, "transitions[1]: n_steps 0 is below 1"},
      // Reward terms validate(Transition) leaves out.
      {"reward.fall NaN", [](auto& m) { m.transitions[0].reward.fall = kNaN; },
       "transitions[0]: reward.fall is nan"},
      {"reward.shaping inf", [](auto& m) { m.transitions[1].reward.shaping = kInf; },
       "transitions[1]: reward.shaping is inf"},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, EpisodeResultRejectsEachBadFieldOnce) {
  EpisodeResult valid;
  valid.objects = 3;
  valid.targets = 1;
  valid.actions = 12;
  valid.end = "success";
  valid.episode_return = -11;
  using Row = MutationRow<EpisodeResult>;
  const std::vector<Row> rows = {
      {"objects 0", [](auto& m) { m.objects = 0; }, "objects 0 is outside [1, 32]"},
      {"objects kMaxObjects + 1", [](auto& m) { m.objects = kMaxObjects + 1; },
       "objects 33 is outside [1, 32]"},
      {"objects kMaxObjects: accepted", [](auto& m) { m.objects = kMaxObjects; }, ""},
      {"targets -1", [](auto& m) { m.targets = -1; }, "targets -1 is outside [0, objects]"},
      {"more targets than objects", [](auto& m) { m.targets = 4; },
       "targets 4 is outside [0, objects]"},
      {"targets 0: accepted", [](auto& m) { m.targets = 0; }, ""},
      {"targets = objects: accepted", [](auto& m) { m.targets = 3; }, ""},
      {"actions -1", [](auto& m) { m.actions = -1; }, "actions -1 is negative"},
      {"end 'fell': accepted", [](auto& m) { m.end = "fell"; }, ""},
      {"end 'step_limit': accepted", [](auto& m) { m.end = "step_limit"; }, ""},
      {"end 'unstable': accepted", [](auto& m) { m.end = "unstable"; }, ""},
      // "none" names EpisodeEnd::kNone, which no finished episode has.
      {"end 'none'", [](auto& m) { m.end = "none"; }, "end 'none' is no episode end"},
      {"end empty", [](auto& m) { m.end.clear(); }, "end '' is no episode end"},
      // The sentence quotes at most 64 characters of a long end.
      {"end of 100 characters", [](auto& m) { m.end = std::string(100, 'x'); },
       "end '" + std::string(64, 'x') + "' is no episode end"},
      {"episode_return NaN", [](auto& m) { m.episode_return = kNaN; }, "episode_return is nan"},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, WeightsPacketRejectsEachBadFieldOnce) {
  WeightsPacket valid;
  valid.version = 1;
  valid.learner_updates = 100;
  valid.architecture = "per_object_td3 v1";
  valid.blob = "some packed networks";
  valid.checksum = fnv1a64(valid.blob);
  using Row = MutationRow<WeightsPacket>;
  const std::vector<Row> rows = {
      {"version 0", [](auto& m) { m.version = 0; }, "version is 0 (publishes count from 1)"},
      {"learner_updates -1", [](auto& m) { m.learner_updates = -1; }, "learner_updates is negative"},
      {"architecture empty", [](auto& m) { m.architecture.clear(); }, "architecture is empty"},
      {"architecture kMaxText + 1", [](auto& m) { m.architecture = std::string(kMaxText + 1, 'a'); },
       "architecture has 4097 entries (at most 4096 allowed)"},
      {"blob empty", [](auto& m) { m.blob.clear(); }, "blob is empty"},
      {"blob kMaxWeightsBytes + 1", [](auto& m) { m.blob.resize(kMaxWeightsBytes + 1); },
       "blob has 67108865 entries (at most 67108864 allowed)"},
      {"one blob byte changed", [](auto& m) { m.blob[0] = 'S'; },
       "checksum does not match fnv1a64(blob)"},
      {"checksum off by one", [](auto& m) { m.checksum += 1; },
       "checksum does not match fnv1a64(blob)"},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, CurriculumBroadcastRejectsEachBadFieldOnce) {
  CurriculumBroadcast valid;
  valid.version = 4;
  valid.state.mu = 3;
  valid.state.zeta = 0.5;
  valid.state.episodes = 40;
  valid.state.window_objects = {3, 2};
  valid.state.window_successes = {true, false};
  using Row = MutationRow<CurriculumBroadcast>;
  const std::vector<Row> rows = {
      {"version 0", [](auto& m) { m.version = 0; }, "version is 0 (publishes count from 1)"},
      {"mu 0", [](auto& m) { m.state.mu = 0; }, "state.mu 0 is out of range"},
      {"mu kMaxObjects + 1", [](auto& m) { m.state.mu = kMaxObjects + 1; },
       "state.mu 33 is out of range"},
      {"paper_targets 0", [](auto& m) { m.state.paper_targets = 0; },
       "state.paper_targets is below 1"},
      {"zeta NaN", [](auto& m) { m.state.zeta = kNaN; }, "state.zeta is nan"},
      {"zeta -0.1", [](auto& m) { m.state.zeta = -0.1; }, "state.zeta is outside [0, 1]"},
      {"zeta 1.5", [](auto& m) { m.state.zeta = 1.5; }, "state.zeta is outside [0, 1]"},
      {"zeta 0 and epsilon 1: accepted", [](auto& m) { m.state.zeta = 0; m.state.epsilon = 1; }, ""},
      {"epsilon NaN", [](auto& m) { m.state.epsilon = kNaN; }, "state.epsilon is outside [0, 1]"},
      {"epsilon 1.5", [](auto& m) { m.state.epsilon = 1.5; }, "state.epsilon is outside [0, 1]"},
      {"delta -0.1", [](auto& m) { m.state.delta = -0.1; }, "state.delta is negative or not finite"},
      {"delta inf", [](auto& m) { m.state.delta = kInf; }, "state.delta is negative or not finite"},
      {"episodes -1", [](auto& m) { m.state.episodes = -1; }, "state.episodes is negative"},
      {"a window success missing", [](auto& m) { m.state.window_successes.pop_back(); },
       "state.window_objects and state.window_successes differ in length"},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, SampleRequestNeedsABatchSizeFromOneToTheMaximum) {
  SampleRequest valid;
  valid.batch_size = 256;
  using Row = MutationRow<SampleRequest>;
  const std::vector<Row> rows = {
      {"batch_size 0", [](auto& m) { m.batch_size = 0; }, "batch_size 0 is outside [1, 4096]"},
      {"batch_size kMaxBatchTransitions + 1", [](auto& m) { m.batch_size = kMaxBatchTransitions + 1; },
       "batch_size 4097 is outside [1, 4096]"},
      {"batch_size 1: accepted", [](auto& m) { m.batch_size = 1; }, ""},
      {"batch_size kMaxBatchTransitions: accepted",
       [](auto& m) { m.batch_size = kMaxBatchTransitions; }, ""},
  };
  expect_rows(valid, rows, check);
}

TEST(ProtocolValidateTest, SampleReplyRejectsEachBadFieldOnce) {
  SampleReply valid;
  valid.status = SampleStatus::kOk;
  valid.demo_count = 1;
  valid.transitions = {valid_transition(), valid_transition(1)};
  valid.figures.inserts = 10;
  valid.figures.samples = 2;
  using Row = MutationRow<SampleReply>;
  const std::vector<Row> rows = {
      {"status 3", [](auto& m) { m.status = static_cast<SampleStatus>(3); },
       "status 3 is no SampleStatus"},
      {"kMaxBatchTransitions + 1 transitions",
       [](auto& m) { m.transitions.resize(kMaxBatchTransitions + 1, valid_transition()); },
       "transitions has 4097 entries (at most 4096 allowed)"},
      {"ok with no transitions", [](auto& m) { m.transitions.clear(); m.demo_count = 0; },
       "status ok with no transitions"},
      {"retry with transitions", [](auto& m) { m.status = SampleStatus::kRetry; },
       "transitions with status not ok"},
      {"retry, empty: accepted",
       [](auto& m) { m.status = SampleStatus::kRetry; m.transitions.clear(); m.demo_count = 0; },
       ""},
      {"not ready, empty: accepted",
       [](auto& m) { m.status = SampleStatus::kNotReady; m.transitions.clear(); m.demo_count = 0; },
       ""},
      {"demo_count 3 of 2", [](auto& m) { m.demo_count = 3; }, "demo_count exceeds the transitions"},
      {"demo_count = all: accepted", [](auto& m) { m.demo_count = 2; }, ""},
      {"figures.inserts -1", [](auto& m) { m.figures.inserts = -1; },
       "figures.inserts -1 is negative"},
      {"figures.samples -1", [](auto& m) { m.figures.samples = -1; },
       "figures.samples -1 is negative"},
      {"an invalid transition", [](auto& m) { m.transitions[1].actor_id = -1; },
       "transitions[1]: actor_id -1 is negative"},
      {"reward.fall inf", [](auto& m) { m.transitions[0].reward.fall = kInf; },
       "transitions[0]: reward.fall is inf"},
  };
  expect_rows(valid, rows, check);
}

}  // namespace
}  // namespace flatslide::protocol
