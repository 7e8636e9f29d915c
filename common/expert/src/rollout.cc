#include "flatslide/rollout.h"

namespace flatslide {

EpisodeSummary run_episode(SlideEnv& env, Policy& policy, const Scene& scene,
                           uint64_t episode_seed, const StepObserver& observer) {
  env.reset(scene);
  policy.begin_episode(env, episode_seed);
  EpisodeSummary summary;
  while (!env.done()) {
    const SlideAction action = policy.act(env);
    const StepResult result = env.step(action);
    summary.taken.push_back(action);
    if (observer) observer(action, result);
  }
  summary.end = env.end();
  summary.actions = env.steps();
  return summary;
}

}  // namespace flatslide
