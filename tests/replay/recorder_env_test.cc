// Recording real SlideEnv episodes (one target near the x_max edge).
#include <gtest/gtest.h>

#include <numbers>

#include <opencv2/core.hpp>

#include "flatslide/masks.h"
#include "flatslide/recorder.h"
#include "flatslide/replay_buffer.h"

namespace flatslide {
namespace {

constexpr double kPi = std::numbers::pi;

// One 6 cm square target whose centroid is 5 cm inside the x_max edge.
Scene target_near_x_max() {
  Scene s;
  ObjectSpec o;
  o.shape = {ShapeKind::kRectangle, 0.06, 0.06, 0.015};
  o.pose = {TableSpec{}.size_x / 2 - 0.05, 0.0, 0};
  o.target = true;
  s.objects.push_back(o);
  return s;
}

const EpisodeMeta kMeta{/*episode_id=*/17, /*actor_id=*/3, /*from_demo_state=*/false};

// A sideways slide, then 3.5 cm toward the edge: success on step 2.
struct TwoSlides {
  std::vector<ObjectState> start, after1, after2;
  std::vector<StepResult> results;
  std::vector<Transition> recorded;
};

TwoSlides record_two_slides(int n_step, double gamma) {
  SlideEnv env(EnvConfig{});
  EpisodeRecorder recorder(n_step, gamma);
  env.reset(target_near_x_max());
  recorder.begin(env, kMeta);
  TwoSlides out;
  out.start = env.states();
  for (const SlideAction& a : {SlideAction{0, 0.02, kPi / 2}, SlideAction{0, 0.035, 0.0}}) {
    out.results.push_back(env.step(a));
    recorder.observe(a, out.results.back());
  }
  out.after1 = out.results[0].states;
  out.after2 = out.results[1].states;
  out.recorded = recorder.transitions();
  EXPECT_EQ(recorder.dropped(), 0) << recorder.last_drop_reason();
  return out;
}

void expect_poses(const StateRecord& s, const std::vector<ObjectState>& want) {
  ASSERT_EQ(s.objects.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(s.objects[i].pose.x, want[i].pose.x);
    EXPECT_EQ(s.objects[i].pose.y, want[i].pose.y);
    EXPECT_EQ(s.objects[i].pose.yaw, want[i].pose.yaw);
    EXPECT_EQ(s.objects[i].fell, want[i].fell);
  }
}

TEST(EpisodeRecorderTest, TwoSlidesGiveTwoOneStepTransitions) {
  const TwoSlides e = record_two_slides(/*n_step=*/1, /*gamma=*/0.9);
  ASSERT_EQ(e.results[1].end, EpisodeEnd::kSuccess);
  ASSERT_EQ(e.recorded.size(), 2u);
  const Transition& t0 = e.recorded[0];
  const Transition& t1 = e.recorded[1];
  expect_poses(t0.state, e.start);
  expect_poses(t0.next, e.after1);
  expect_poses(t1.state, e.after1);
  expect_poses(t1.next, e.after2);
  EXPECT_TRUE(t0.state.objects[0].target);
  EXPECT_EQ(t0.action.chosen.angle, kPi / 2);
  EXPECT_EQ(t0.action.executed_distance, e.results[0].primitive.executed_distance);
  EXPECT_TRUE(t0.action.executed);
  EXPECT_EQ(t0.reward.sparse, -1.0);
  EXPECT_EQ(t0.reward.total, e.results[0].reward.total);
  EXPECT_FALSE(t0.terminal);
  EXPECT_EQ(t0.discount, 0.9);
  EXPECT_EQ(t1.reward.sparse, 0.0);
  EXPECT_TRUE(t1.terminal);
  EXPECT_FALSE(t1.truncated);
  EXPECT_EQ(t1.discount, 0.0);
  EXPECT_EQ(t0.step, 0);
  EXPECT_EQ(t1.step, 1);
  EXPECT_EQ(t1.episode_id, 17u);
  EXPECT_EQ(t1.actor_id, 3);
}

TEST(EpisodeRecorderTest, TwoStepReturnSpansTheWholeEpisode) {
  const TwoSlides e = record_two_slides(/*n_step=*/2, /*gamma=*/0.9);
  ASSERT_EQ(e.recorded.size(), 2u);
  EXPECT_EQ(e.recorded[0].n_steps, 2);
  EXPECT_EQ(e.recorded[0].n_step_return,
            e.results[0].reward.total + 0.9 * e.results[1].reward.total);
  EXPECT_TRUE(e.recorded[0].terminal);
  expect_poses(e.recorded[0].next, e.after2);
  EXPECT_EQ(e.recorded[1].n_steps, 1);
}

TEST(EpisodeRecorderTest, StepLimitGivesATruncatedTransitionThatBootstraps) {
  EnvConfig config;
  config.task.max_steps = 1;
  SlideEnv env(config);
  EpisodeRecorder recorder(/*n_step=*/1, /*gamma=*/0.95);
  env.reset(target_near_x_max());
  recorder.begin(env, kMeta);
  const SlideAction a{0, 0.01, kPi};
  recorder.observe(a, env.step(a));
  ASSERT_EQ(recorder.transitions().size(), 1u);
  const Transition& t = recorder.transitions()[0];
  EXPECT_TRUE(t.truncated);
  EXPECT_FALSE(t.terminal);
  EXPECT_EQ(t.discount, 0.95);
  EXPECT_THROW(recorder.observe(a, StepResult{}), std::logic_error);  // episode over
}

TEST(EpisodeRecorderTest, RecordedStatesRenderTheSameMasksAsTheEnv) {
  SlideEnv env(EnvConfig{});
  Scene scene = target_near_x_max();
  ObjectSpec other;
  other.pose = {-0.05, 0.05, 0.4};
  scene.objects.push_back(other);
  env.reset(scene);
  const StateRecord s = state_from_env(env);
  MaskRenderer renderer(MaskConfig{}, env.config().sim.workspace);
  GlobalMasks from_env, from_record;
  renderer.render_global(env.scene(), env.states(), from_env);
  renderer.render_global(to_scene(s), states(s), from_record);
  EXPECT_EQ(cv::countNonZero(from_env.objects != from_record.objects), 0);
  EXPECT_EQ(cv::countNonZero(from_env.targets != from_record.targets), 0);
  EXPECT_GT(cv::countNonZero(from_record.targets), 0);
}

TEST(EpisodeRecorderTest, RecordedTransitionsGoIntoTheBuffer) {
  const TwoSlides e = record_two_slides(/*n_step=*/1, /*gamma=*/0.95);
  BufferOptions o;
  o.limiter.min_size_to_sample = 1;
  ReplayBuffer buffer(o);
  for (const Transition& t : e.recorded) buffer.insert(t);
  EXPECT_EQ(buffer.size(), 2u);
}

}  // namespace
}  // namespace flatslide
