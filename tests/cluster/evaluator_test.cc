// The evaluator's core (evaluator/evaluator.h).
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "cluster_fixture.h"
#include "flatslide/evaluator.h"
#include "flatslide/scene_file.h"
#include "flatslide/weights_codec.h"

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
  EXPECT_FALSE(eval.run_next().has_value());  // one action per call: r3's first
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

// One action per call, yet the figures of whole episodes: the report equals
// run_agent_episodes on the same scenes with the same weights.
TEST(EvaluatorCoreTest, ActionByActionGivesTheFiguresOfWholeEpisodes) {
  const auto dir = fresh_dir("flatslide_evaluator_steps");
  EvaluatorConfig c;
  c.every_versions = 1;
  c.suites = {"r3"};
  c.episodes_per_suite = 2;
  LearnerCore learner(world(), {}, small_learner_model(), small_learned(), dir / "learner");
  const protocol::WeightsPacket w = learner.next_weights();
  EvaluatorCore eval(world(), c, small_learned(), dir);
  std::string error;
  ASSERT_TRUE(eval.offer(w, &error)) << error;
  int calls = 0;
  std::optional<protocol::EvalReport> r;
  while (!r && eval.busy()) {
    r = eval.run_next();
    ++calls;
  }
  ASSERT_TRUE(r.has_value());

  auto agent = small_learned();
  unpack_weights(w, *agent);
  Suite suite = load_suite_file(repository_root() + "/deploy/suites/r3.yaml");
  suite.scenes.resize(2);
  const AppConfig app = world();
  SlideEnv env(EnvConfig{app.sim, app.task, app.reward});
  const EpisodeTally t = run_agent_episodes(env, *agent, suite.scenes, app.seed);
  EXPECT_EQ(r->episodes, 2);
  EXPECT_DOUBLE_EQ(r->success_rate, t.success_rate());
  EXPECT_DOUBLE_EQ(r->mean_actions, t.mean_actions());
  EXPECT_EQ(r->falls, t.falls);
  ASSERT_GT(t.actions, t.episodes);  // episodes of several actions, so calls tell
  EXPECT_EQ(calls, t.actions);       // one call per action
}

TEST(EvaluatorCoreTest, AMissingSuiteIsAClearError) {
  EvaluatorConfig c;
  c.suites = {"no_such_suite"};
  EXPECT_ANY_THROW(EvaluatorCore(world(), c, small_learned(),
                                 fresh_dir("flatslide_eval_missing")));
}

}  // namespace
}  // namespace flatslide
