// N-step returns on a hand-made 4-step episode with gamma 0.5.
#include <gtest/gtest.h>

#include <vector>

#include "flatslide/recorder.h"
#include "replay_test_util.h"

namespace flatslide {
namespace {

constexpr double kGamma = 0.5;

// Step t moves object 0 to x = t + 1 (so next states are recognisable) and
// pays rewards[t]; the last step ends the episode with `end`.
std::vector<Transition> episode(const std::vector<double>& rewards, EpisodeEnd end) {
  std::vector<Transition> steps;
  for (size_t t = 0; t < rewards.size(); ++t) {
    Transition s = testing::make_transition(/*episode_id=*/7);
    s.state.objects[0].pose.x = static_cast<double>(t);
    s.next.objects[0].pose.x = static_cast<double>(t + 1);
    s.step = static_cast<int>(t);
    s.reward.total = rewards[t];
    s.n_step_return = rewards[t];
    const bool last = t + 1 == rewards.size();
    s.terminal = last && end == EpisodeEnd::kSuccess;
    s.truncated = last && end == EpisodeEnd::kStepLimit;
    s.discount = s.terminal ? 0 : kGamma;
    steps.push_back(s);
  }
  return steps;
}

std::vector<Transition> accumulate(int n, const std::vector<Transition>& steps) {
  NStepAccumulator acc(n, kGamma);
  std::vector<Transition> out;
  for (const Transition& s : steps) acc.push(s, out);
  EXPECT_EQ(acc.pending(), 0);
  return out;
}

struct Expected {
  int step;
  int n_steps;
  double ret;
  double discount;
  double next_x;
  bool terminal;
  bool truncated;
};

void expect_transitions(const std::vector<Transition>& got, const std::vector<Expected>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("transition " + std::to_string(i));
    EXPECT_EQ(got[i].step, want[i].step);
    EXPECT_EQ(got[i].state.objects[0].pose.x, want[i].step);
    EXPECT_EQ(got[i].n_steps, want[i].n_steps);
    EXPECT_EQ(got[i].n_step_return, want[i].ret);
    EXPECT_EQ(got[i].discount, want[i].discount);
    EXPECT_EQ(got[i].next.objects[0].pose.x, want[i].next_x);
    EXPECT_EQ(got[i].terminal, want[i].terminal);
    EXPECT_EQ(got[i].truncated, want[i].truncated);
    EXPECT_EQ(validate(got[i]), "");
  }
}

// Rewards -1, -0.5 (an extra reward of 0.5), -1, then success (0).
const std::vector<double> kRewards = {-1, -0.5, -1, 0};

TEST(NStepTest, ThreeStepReturnsOfATerminalEpisode) {
  expect_transitions(accumulate(3, episode(kRewards, EpisodeEnd::kSuccess)),
                     {{0, 3, -1 - 0.25 - 0.25, 0.125, 3, false, false},
                      {1, 3, -0.5 - 0.5 + 0, 0, 4, true, false},
                      {2, 2, -1 + 0, 0, 4, true, false},
                      {3, 1, 0, 0, 4, true, false}});
}

TEST(NStepTest, TruncatedEpisodeStillBootstrapsWithGammaToTheN) {
  std::vector<double> rewards = kRewards;
  rewards[3] = -1;  // the step limit hits instead of success
  expect_transitions(accumulate(3, episode(rewards, EpisodeEnd::kStepLimit)),
                     {{0, 3, -1.5, 0.125, 3, false, false},
                      {1, 3, -0.5 - 0.5 - 0.25, 0.125, 4, false, true},
                      {2, 2, -1 - 0.5, 0.25, 4, false, true},
                      {3, 1, -1, 0.5, 4, false, true}});
}

TEST(NStepTest, OneStepPassesTransitionsThrough) {
  expect_transitions(accumulate(1, episode(kRewards, EpisodeEnd::kSuccess)),
                     {{0, 1, -1, 0.5, 1, false, false},
                      {1, 1, -0.5, 0.5, 2, false, false},
                      {2, 1, -1, 0.5, 3, false, false},
                      {3, 1, 0, 0, 4, true, false}});
}

TEST(NStepTest, WindowLongerThanTheEpisodeSpansToItsEnd) {
  expect_transitions(accumulate(10, episode(kRewards, EpisodeEnd::kSuccess)),
                     {{0, 4, -1 - 0.25 - 0.25 + 0, 0, 4, true, false},
                      {1, 3, -1, 0, 4, true, false},
                      {2, 2, -1, 0, 4, true, false},
                      {3, 1, 0, 0, 4, true, false}});
}

TEST(NStepTest, EmitsEachTransitionOnceItsWindowIsComplete) {
  NStepAccumulator acc(/*n=*/2, kGamma);
  const std::vector<Transition> steps = episode(kRewards, EpisodeEnd::kSuccess);
  std::vector<Transition> out;
  acc.push(steps[0], out);
  EXPECT_EQ(out.size(), 0u);
  acc.push(steps[1], out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].n_step_return, -1.25);
  EXPECT_EQ(acc.pending(), 1);
}

TEST(NStepTest, FlushOfAnAbandonedEpisodeBootstrapsFromTheLastState) {
  NStepAccumulator acc(/*n=*/3, kGamma);
  const std::vector<Transition> steps = episode(kRewards, EpisodeEnd::kSuccess);
  std::vector<Transition> out;
  acc.push(steps[0], out);
  acc.push(steps[1], out);
  acc.flush(out);
  expect_transitions(out, {{0, 2, -1.25, 0.25, 2, false, false},
                           {1, 1, -0.5, 0.5, 2, false, false}});
}

TEST(NStepTest, RejectsBadNAndGamma) {
  EXPECT_THROW(NStepAccumulator(/*n=*/0, kGamma), std::invalid_argument);
  EXPECT_THROW(NStepAccumulator(/*n=*/1, /*gamma=*/1.5), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
