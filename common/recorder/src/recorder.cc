#include "flatslide/recorder.h"

#include <cmath>
#include <stdexcept>

namespace flatslide {
namespace {

void check_n_gamma(int n, double gamma) {
  if (n < 1) throw std::invalid_argument("n_step " + std::to_string(n) + " is below 1");
  if (!(gamma >= 0 && gamma <= 1)) {
    throw std::invalid_argument("gamma " + std::to_string(gamma) + " is outside [0, 1]");
  }
}

bool is_terminal(EpisodeEnd end) {
  return end == EpisodeEnd::kSuccess || end == EpisodeEnd::kFell || end == EpisodeEnd::kUnstable;
}

// `before` with its objects moved to `after` (shapes, targets, table kept).
StateRecord moved(const StateRecord& before, const std::vector<ObjectState>& after) {
  if (after.size() != before.objects.size()) {
    throw std::invalid_argument("one_step_transition: result has " + std::to_string(after.size()) +
                                " object states, the state before " +
                                std::to_string(before.objects.size()));
  }
  StateRecord next = before;
  for (size_t i = 0; i < after.size(); ++i) {
    ObjectRecord& o = next.objects[i];
    o.pose = after[i].pose;
    o.z = after[i].z;
    o.tilt = after[i].tilt;
    o.fell = after[i].fell;
  }
  return next;
}

}  // namespace

Transition one_step_transition(const StateRecord& before, const SlideAction& action,
                               const StepResult& result, const EpisodeMeta& meta, int step,
                               double gamma) {
  Transition t;
  t.state = before;
  t.next = moved(before, result.states);
  t.action.chosen = action;
  t.action.executed_distance = result.primitive.executed_distance;
  t.action.executed = result.primitive.executed;
  t.reward = result.reward;
  t.n_steps = 1;
  t.n_step_return = result.reward.total;
  t.terminal = is_terminal(result.end);
  t.truncated = result.end == EpisodeEnd::kStepLimit;
  t.discount = t.terminal ? 0.0 : gamma;
  t.episode_id = meta.episode_id;
  t.step = step;
  t.actor_id = meta.actor_id;
  t.from_demo_state = meta.from_demo_state;
  return t;
}

Transition one_step_transition(const StateRecord& before, const PressAction& action,
                               const StepResult& result, const EpisodeMeta& meta, int step,
                               double gamma) {
  const SlideAction chosen{result.primitive.pressed_object, action.distance, action.angle};
  Transition t = one_step_transition(before, chosen, result, meta, step, gamma);
  t.action.is_press = true;
  t.action.press = action;
  return t;
}

// ---- NStepAccumulator ----

NStepAccumulator::NStepAccumulator(int n, double gamma) : n_(n), gamma_(gamma) {
  check_n_gamma(n, gamma);
}

Transition NStepAccumulator::fold() const {
  Transition t = window_.front();
  const Transition& last = window_.back();
  double ret = 0;
  double weight = 1;  // gamma^i
  for (const Transition& s : window_) {
    ret += weight * s.reward.total;
    weight *= gamma_;
  }
  t.n_steps = static_cast<int>(window_.size());
  t.n_step_return = ret;
  t.next = last.next;
  t.terminal = last.terminal;
  t.truncated = last.truncated;
  t.discount = last.terminal ? 0.0 : weight;  // weight = gamma^n_steps here
  return t;
}

void NStepAccumulator::push(const Transition& one_step, std::vector<Transition>& out) {
  window_.push_back(one_step);
  if (one_step.terminal || one_step.truncated) {
    flush(out);
    return;
  }
  if (static_cast<int>(window_.size()) == n_) {
    out.push_back(fold());
    window_.pop_front();
  }
}

void NStepAccumulator::flush(std::vector<Transition>& out) {
  while (!window_.empty()) {
    out.push_back(fold());
    window_.pop_front();
  }
}

// ---- EpisodeRecorder ----

EpisodeRecorder::EpisodeRecorder(int n_step, double gamma)
    : gamma_(gamma), accumulator_(n_step, gamma) {}

void EpisodeRecorder::begin(const SlideEnv& env, const EpisodeMeta& meta) {
  finish();
  meta_ = meta;
  last_ = state_from_env(env);
  step_ = 0;
  active_ = !env.done();
}

void EpisodeRecorder::observe(const SlideAction& action, const StepResult& result) {
  if (!active_) throw std::logic_error("EpisodeRecorder::observe outside an episode");
  push(one_step_transition(last_, action, result, meta_, step_, gamma_), result);
}

void EpisodeRecorder::observe(const PressAction& action, const StepResult& result) {
  if (!active_) throw std::logic_error("EpisodeRecorder::observe outside an episode");
  push(one_step_transition(last_, action, result, meta_, step_, gamma_), result);
}

void EpisodeRecorder::push(const Transition& t, const StepResult& result) {
  last_ = t.next;
  ++step_;
  active_ = !result.done();
  scratch_.clear();
  accumulator_.push(t, scratch_);
  emit(scratch_);
}

void EpisodeRecorder::finish() {
  scratch_.clear();
  accumulator_.flush(scratch_);
  emit(scratch_);
  active_ = false;
}

void EpisodeRecorder::emit(std::vector<Transition>& completed) {
  for (Transition& t : completed) {
    std::string why = validate(t);
    if (why.empty()) {
      out_.push_back(std::move(t));
    } else {
      ++dropped_;
      last_drop_reason_ = std::move(why);
    }
  }
}

}  // namespace flatslide
