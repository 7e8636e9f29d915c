#include "flatslide/env.h"

#include <stdexcept>

namespace flatslide {

SlideEnv::SlideEnv(const EnvConfig& config) : config_(config) {}

void SlideEnv::reset(const Scene& scene) {
  sim_ = std::make_unique<Simulator>(config_.sim, scene);
  begin_episode();
}

void SlideEnv::reset(const SimState& state) {
  sim_ = std::make_unique<Simulator>(config_.sim, state);
  begin_episode();
}

void SlideEnv::begin_episode() {
  states_ = sim_->object_states();
  status_ = evaluate_task(sim_->scene(), states_, config_.sim.workspace, config_.task);
  reward_.emplace(status_, states_, config_.reward);
  steps_ = 0;
  end_ = EpisodeEnd::kNone;
  // A scene that starts solved or broken ends before any action.
  if (status_.any_fell) end_ = EpisodeEnd::kFell;
  else if (status_.success()) end_ = EpisodeEnd::kSuccess;
}

std::vector<bool> SlideEnv::slidable() const {
  const WorkspaceConfig& w = config_.sim.workspace;
  std::vector<bool> out(states_.size());
  for (size_t i = 0; i < states_.size(); ++i) {
    const Vec2 p{states_[i].pose.x, states_[i].pose.y};
    out[i] = !states_[i].fell && norm(p - w.robot_base) <= w.usable_reach();
  }
  return out;
}

StepResult SlideEnv::step(const SlideAction& action) {
  if (!sim_ || done()) throw std::logic_error("SlideEnv::step after the episode ended");
  return finish_step(sim_->slide(action));
}

StepResult SlideEnv::step(const PressAction& action) {
  if (!sim_ || done()) throw std::logic_error("SlideEnv::step after the episode ended");
  return finish_step(sim_->press_and_drag(action));
}

StepResult SlideEnv::finish_step(PrimitiveReport report) {
  StepResult r;
  r.primitive = std::move(report);
  ++steps_;
  const TaskStatus before = status_;
  states_ = sim_->object_states();
  status_ = evaluate_task(sim_->scene(), states_, config_.sim.workspace, config_.task);
  r.reward = reward_->step(before, status_, states_);
  r.status = status_;
  r.states = states_;
  if (r.primitive.unstable) end_ = EpisodeEnd::kUnstable;
  else if (status_.any_fell) end_ = EpisodeEnd::kFell;
  else if (status_.success()) end_ = EpisodeEnd::kSuccess;
  else if (steps_ >= config_.task.max_steps) end_ = EpisodeEnd::kStepLimit;
  r.end = end_;
  return r;
}

}  // namespace flatslide
