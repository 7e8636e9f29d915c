// run_episodes' tally: why episodes ended, and for falls which object fell.
#include <gtest/gtest.h>

#include <vector>

#include "flatslide/rollout.h"
#include "scenes.h"

namespace flatslide {
namespace {

// Plays a fixed list of slides, the last one repeated.
class ScriptedSlides : public Policy {
 public:
  explicit ScriptedSlides(std::vector<SlideAction> slides) : slides_(std::move(slides)) {}
  void begin_episode(const SlideEnv&, uint64_t) override { next_ = 0; }
  SlideAction act(const SlideEnv&) override {
    return slides_[std::min(next_++, slides_.size() - 1)];
  }
  std::string_view name() const override { return "scripted"; }

 private:
  std::vector<SlideAction> slides_;
  size_t next_ = 0;
};

EpisodeTally tally(const Scene& scene, std::vector<SlideAction> slides, int max_steps = 15,
                   bool table_guard = true, bool shove_guard = true) {
  EnvConfig config;
  config.task.max_steps = max_steps;
  config.sim.primitive.keep_on_table = table_guard;
  config.sim.primitive.guard_shoved = shove_guard;
  SlideEnv env(config);
  ScriptedSlides policy(std::move(slides));
  return run_episodes(env, policy, {scene}, /*first_seed=*/1);
}

// The target 4 cm from x_max slid 12 cm toward it: it falls itself.
TEST(RolloutTallyTest, ASlidTargetThatFallsCountsAsPushedAndTarget) {
  const EpisodeTally t =
      tally(testing::target_near_edge(), {{0, 0.12, 0.0}}, 15, /*table_guard=*/false);
  EXPECT_EQ(t.episodes, 1);
  EXPECT_EQ(t.falls, 1);
  EXPECT_EQ(t.falls_pushed, 1);
  EXPECT_EQ(t.falls_target, 1);
  EXPECT_EQ(t.step_limits, 0);
}

// The target shoves an obstacle lying between it and x_max over the edge and
// stays on the table itself (the shove guard, which would stop that slide
// short, is off).
TEST(RolloutTallyTest, AnObstacleKnockedOffCountsAsNeitherPushedNorTarget) {
  Scene s;
  s.objects.push_back(testing::rectangle(/*x=*/0.10, /*y=*/0.0, 0.05, 0.05, /*target=*/true));
  s.objects.push_back(testing::rectangle(/*x=*/0.165, /*y=*/0.0, 0.05, 0.05, /*target=*/false));
  const EpisodeTally t = tally(s, {{0, 0.06, 0.0}}, 15, /*table_guard=*/true,
                               /*shove_guard=*/false);
  EXPECT_EQ(t.falls, 1);
  EXPECT_EQ(t.falls_pushed, 0);
  EXPECT_EQ(t.falls_target, 0);
}

// Short slides of the far obstacle never end the task: the step limit does.
TEST(RolloutTallyTest, UselessSlidesEndAtTheStepLimit) {
  const EpisodeTally t = tally(testing::target_near_edge(), {{1, 0.01, 1.0}}, /*max_steps=*/3);
  EXPECT_EQ(t.step_limits, 1);
  EXPECT_EQ(t.falls, 0);
  EXPECT_EQ(t.successes, 0);
  EXPECT_EQ(t.actions, 3);
}

}  // namespace
}  // namespace flatslide
