// Demonstration-state starts (Algorithm 1, lines 7-9): an episode that
// starts from a state on a demonstration trajectory instead of a fresh
// random scene.
//
// Our reading: the demonstration is the scripted expert's episode on the
// scene the curriculum drew for this episode (run in `env` at the moment of
// the start, so no trajectories have to be stored or shipped between
// processes; the expert is deterministic for a scene and a seed, so the same
// demonstration comes back for the same draw). When the expert succeeds in
// L >= 2 actions, the start is the state j actions before the end, with j
// uniform in [1, min(L - 1, max_back)]: "near the completion of the task"
// (paper 4.4), the task's hardest states left to the random starts. When the
// expert fails or needs a single action, there is no demonstration state:
// the caller starts from the scene itself.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "flatslide/env.h"
#include "flatslide/expert.h"

namespace flatslide {

struct DemoStart {
  SimState state;            // the start: SlideEnv::reset(state) continues from it
  int expert_actions = 0;    // L, the demonstration's length in actions
  int actions_before_end = 0;  // j: the demonstration needed j more actions from here
};

// Runs the expert on `scene` in `env` (env is reset and left at the end of
// the demonstration: call env.reset(result->state) to begin the episode).
// `max_back` >= 1 caps j; `seed` draws j and seeds the expert.
std::optional<DemoStart> demonstration_start(SlideEnv& env, ScriptedExpert& expert,
                                             const Scene& scene, uint64_t seed, int max_back);

// The same demonstration one expert action at a time, for a caller with
// other work between actions (an actor's heartbeat): begin(), then step()
// until it returns true; result() is then what demonstration_start returns.
class DemonstrationRun {
 public:
  void begin(SlideEnv& env, ScriptedExpert& expert, const Scene& scene, uint64_t seed,
             int max_back);
  // One expert action unless the demonstration has ended; true once it has.
  bool step(SlideEnv& env, ScriptedExpert& expert);
  // After step() returned true; moves the start out.
  std::optional<DemoStart> result(const SlideEnv& env);

 private:
  std::vector<SimState> states_;  // states_[i]: before the expert's action i
  uint64_t seed_ = 0;
  int max_back_ = 1;
};

}  // namespace flatslide
