// Turning episodes into transitions: 1-step transitions from env steps
// (EpisodeRecorder) and N-step transitions from 1-step ones
// (NStepAccumulator). Not thread-safe: one recorder per episode stream.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "flatslide/env.h"
#include "flatslide/transition.h"

namespace flatslide {

// The env's current state: make_state(env.scene(), env.states()).
StateRecord state_from_env(const SlideEnv& env);

// Where an episode comes from; copied into each of its transitions.
struct EpisodeMeta {
  uint64_t episode_id = 0;
  int actor_id = 0;
  bool from_demo_state = false;
};

// The 1-step transition of env step number `step` (0-based): from `before`
// (the state the policy saw) by `action` to result.states (shapes, targets
// and table taken from `before`). terminal when result.end is success, fell
// or unstable; truncated when it is the step limit; discount = gamma, or 0
// when terminal. Throws std::invalid_argument when result.states and
// before.objects differ in size.
Transition one_step_transition(const StateRecord& before, const SlideAction& action,
                               const StepResult& result, const EpisodeMeta& meta, int step,
                               double gamma);
// The same for a press-and-drag action (ArbitraryTD3; transition.h):
// action.is_press set, chosen = {result.primitive.pressed_object, d, theta}.
Transition one_step_transition(const StateRecord& before, const PressAction& action,
                               const StepResult& result, const EpisodeMeta& meta, int step,
                               double gamma);

// Folds the 1-step transitions of one episode, pushed in step order, into
// N-step transitions. The transition starting at step t spans
// m = min(n, T - t) steps, where T is the step at which the episode ended
// (or was flushed):
//   n_step_return = sum_{i < m} gamma^i r_{t+i}   (r = reward.total)
//   next          = the state after step t + m - 1
//   terminal      = that step ended the episode by success/fall/instability
//   truncated     = that step hit the step limit
//   discount      = 0 when terminal, else gamma^m
// state, action, reward and ids are those of step t. With n = 1 a pushed
// transition comes back unchanged except for discount = gamma (0 terminal).
class NStepAccumulator {
 public:
  // Throws std::invalid_argument unless n >= 1 and gamma in [0, 1].
  NStepAccumulator(int n, double gamma);

  // Appends to `out` every transition completed by `one_step`: the one that
  // started n - 1 steps earlier, or, when `one_step` ends the episode
  // (terminal or truncated), all pending ones. Precondition: `one_step`
  // has n_steps == 1 and continues the pending steps' episode.
  void push(const Transition& one_step, std::vector<Transition>& out);
  // Appends the pending transitions with the windows they have (for an
  // episode abandoned without an end: they bootstrap from the last state).
  void flush(std::vector<Transition>& out);
  // Drops the pending transitions.
  void clear() { window_.clear(); }
  int pending() const { return static_cast<int>(window_.size()); }

 private:
  // The transition starting at window_[0] and ending at window_.back().
  Transition fold() const;

  int n_;
  double gamma_;
  std::deque<Transition> window_;  // last < n one-step transitions
};

// Records one episode at a time of a SlideEnv into N-step transitions
// (N and gamma from the constructor). Use:
//   env.reset(scene);  recorder.begin(env, meta);
//   while (!env.done()) { a = ...; r = env.step(a); recorder.observe(a, r); }
//   buffer.insert(...recorder.transitions()...); recorder.clear_output();
// observe() has run_episode's StepObserver signature. run_episode resets the
// env itself, so call env.reset(scene) and begin() before it: the reset is
// deterministic and run_episode's own reset reproduces the same state.
//
// Transitions failing validate() (e.g. a step that went unstable with
// non-finite poses) are dropped, counted and the reason kept; the replay
// never sees them.
class EpisodeRecorder {
 public:
  // Throws std::invalid_argument unless n_step >= 1 and gamma in [0, 1].
  EpisodeRecorder(int n_step, double gamma);

  // Starts an episode from the env's current state (after env.reset()).
  // Pending transitions of an unfinished previous episode are flushed first.
  void begin(const SlideEnv& env, const EpisodeMeta& meta);
  // One env step: `action` taken from the state before, `result` its
  // outcome. Throws std::logic_error before begin() or after the episode
  // ended.
  void observe(const SlideAction& action, const StepResult& result);
  // The same for a press-and-drag step (SlideEnv::step(PressAction)).
  void observe(const PressAction& action, const StepResult& result);
  // Flushes the pending transitions of an episode stopped before its end.
  void finish();

  // Transitions completed so far (all episodes since clear_output()).
  const std::vector<Transition>& transitions() const { return out_; }
  std::vector<Transition>& transitions() { return out_; }
  void clear_output() { out_.clear(); }

  int dropped() const { return dropped_; }
  const std::string& last_drop_reason() const { return last_drop_reason_; }

 private:
  void push(const Transition& one_step, const StepResult& result);
  void emit(std::vector<Transition>& completed);

  double gamma_;
  NStepAccumulator accumulator_;
  EpisodeMeta meta_;
  StateRecord last_;         // the state before the next step
  int step_ = 0;             // steps observed in this episode
  bool active_ = false;      // between begin() and the episode's end
  std::vector<Transition> scratch_;
  std::vector<Transition> out_;
  int dropped_ = 0;
  std::string last_drop_reason_;
};

}  // namespace flatslide
