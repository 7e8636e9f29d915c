// One episode of the sliding task: the simulator, the task's judgement and
// the reward, behind reset/step. Plain C++ types; no transport.
#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "flatslide/reward.h"
#include "flatslide/simulator.h"
#include "flatslide/task.h"

namespace flatslide {

struct EnvConfig {
  SimConfig sim;
  TaskConfig task;
  RewardConfig reward;
};

struct StepResult {
  PrimitiveReport primitive;
  StepReward reward;
  TaskStatus status;                // after the step
  std::vector<ObjectState> states;  // after the step
  EpisodeEnd end = EpisodeEnd::kNone;
  bool done() const { return end != EpisodeEnd::kNone; }
};

class SlideEnv {
 public:
  explicit SlideEnv(const EnvConfig& config);

  // Starts an episode on a new scene (built and settled in MuJoCo).
  void reset(const Scene& scene);
  // Starts an episode from a saved state (a demonstration-state start).
  void reset(const SimState& state);

  // One action. A rejected primitive still counts as a step (the robot
  // wasted it) and pays the sparse reward. Precondition: !done().
  StepResult step(const SlideAction& action);
  StepResult step(const PressAction& action);

  const EnvConfig& config() const { return config_; }
  const Scene& scene() const { return sim_->scene(); }
  const std::vector<ObjectState>& states() const { return states_; }
  const TaskStatus& status() const { return status_; }
  // Objects the policy may choose: on the table and with the centroid in
  // the usable reach (a slide of any other object would be rejected).
  std::vector<bool> slidable() const;
  int steps() const { return steps_; }
  bool done() const { return end_ != EpisodeEnd::kNone; }
  EpisodeEnd end() const { return end_; }
  SimState save() const { return sim_->save(); }
  const Simulator& simulator() const { return *sim_; }

 private:
  void begin_episode();
  StepResult finish_step(PrimitiveReport report);

  EnvConfig config_;
  std::unique_ptr<Simulator> sim_;
  std::optional<RewardTracker> reward_;
  std::vector<ObjectState> states_;
  TaskStatus status_;
  int steps_ = 0;
  EpisodeEnd end_ = EpisodeEnd::kNone;
};

}  // namespace flatslide
