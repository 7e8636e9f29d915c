// The evaluator's core (evaluator/evaluator.h).
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "cluster_fixture.h"
#include "flatslide/evaluator.h"

namespace flatslide {
namespace {

// Episodes until a suite's report, or nothing once the round is over.
std::optional<protocol::EvalReport> next_report(EvaluatorCore& eval) {
  while (eval.busy()) {
    if (auto r = eval.run_next()) return r;
  }
  return std::nullopt;
}

using namespace testing_support;

TEST(EvaluatorCoreTest, DueVersionsAreScoredSuiteBySuite) {
  const auto dir = fresh_dir("flatslide_evaluator");
  EvaluatorConfig c;
  c.every_versions = 2;
  c.suites = {"r3", "c3"};
  c.episodes_per_suite = 2;
  LearnerCore learner(world(), {}, small_learner_model(), small_learned(), dir / "learner");
  EvaluatorCore eval(world(), c, small_learned(), dir);
  std::string error;
  ASSERT_TRUE(eval.offer(learner.next_weights(), &error)) << error;  // v1: not due
  EXPECT_FALSE(eval.busy());
  ASSERT_TRUE(eval.offer(learner.next_weights(), &error)) << error;  // v2: due
  EXPECT_TRUE(eval.busy());
  EXPECT_FALSE(eval.run_next().has_value());  // one episode per call: r3's first of two
  EXPECT_TRUE(eval.busy());
  const auto r3 = next_report(eval);
  ASSERT_TRUE(r3.has_value());
  EXPECT_EQ(r3->suite, "r3");
  EXPECT_EQ(r3->episodes, 2);
  EXPECT_EQ(r3->weights_version, 2u);
  EXPECT_EQ(protocol::validate(*r3), "");
  ASSERT_TRUE(eval.offer(learner.next_weights(), &error));  // v3: not due
  ASSERT_TRUE(eval.offer(learner.next_weights(), &error));  // v4: due, waits for the round
  ASSERT_TRUE(next_report(eval).has_value());
  EXPECT_EQ(eval.last_evaluated_version(), 2u);
  EXPECT_TRUE(eval.busy());  // v4's round began
  EXPECT_EQ(next_report(eval)->weights_version, 4u);
  ASSERT_TRUE(next_report(eval).has_value());
  EXPECT_FALSE(eval.busy());
  EXPECT_EQ(eval.last_evaluated_version(), 4u);
  ASSERT_TRUE(eval.offer(learner.next_weights(), &error));  // v5: not due
  EXPECT_FALSE(eval.busy());
  std::ifstream in(dir / "evals.jsonl");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 4);
}

TEST(EvaluatorCoreTest, AMissingSuiteIsAClearError) {
  EvaluatorConfig c;
  c.suites = {"no_such_suite"};
  EXPECT_ANY_THROW(EvaluatorCore(world(), c, small_learned(),
                                 fresh_dir("flatslide_eval_missing")));
}

}  // namespace
}  // namespace flatslide
