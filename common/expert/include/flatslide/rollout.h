// Running one episode of a Policy in a SlideEnv.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "flatslide/env.h"
#include "flatslide/policy.h"

namespace flatslide {

struct EpisodeSummary {
  EpisodeEnd end = EpisodeEnd::kNone;
  int actions = 0;                   // steps taken (rejected primitives count)
  std::vector<SlideAction> taken;    // the actions, in order
  bool success() const { return end == EpisodeEnd::kSuccess; }
};

// Called after every step with the action and its result (e.g. to record a
// demonstration buffer). May be empty.
using StepObserver = std::function<void(const SlideAction&, const StepResult&)>;

// Resets `env` to `scene`, calls policy.begin_episode(env, episode_seed), then
// steps policy.act() until the episode ends (success, fall, instability or
// TaskConfig::max_steps). A scene that starts solved takes no action.
EpisodeSummary run_episode(SlideEnv& env, Policy& policy, const Scene& scene,
                           uint64_t episode_seed, const StepObserver& observer = {});

// Outcomes of a set of episodes (an evaluation).
struct EpisodeTally {
  int episodes = 0;
  int successes = 0;
  int falls = 0;
  int falls_pushed = 0;  // of the falls: the slid object itself fell (overshoot)
  int falls_target = 0;  // of the falls: a target fell (pushed or knocked off)
  int step_limits = 0;
  int actions = 0;          // summed over all episodes
  int success_actions = 0;  // summed over the successful ones
  double success_rate() const { return episodes > 0 ? double(successes) / episodes : 0; }
  double mean_actions() const { return episodes > 0 ? double(actions) / episodes : 0; }
  // Mean actions of the successful episodes (0 when none succeeded): the
  // paper does not say which of the two means its tables count.
  double mean_success_actions() const {
    return successes > 0 ? double(success_actions) / successes : 0;
  }
};

// Counts the episode that just ended in `env`; `last_slid` is the object the
// last action slid (-1: none or a press), `last` that step's result.
void tally_episode(EpisodeTally& t, const SlideEnv& env, int last_slid, const StepResult& last);

// One episode per scene, scene i with episode seed first_seed + i.
EpisodeTally run_episodes(SlideEnv& env, Policy& policy, const std::vector<Scene>& scenes,
                          uint64_t first_seed);

}  // namespace flatslide
