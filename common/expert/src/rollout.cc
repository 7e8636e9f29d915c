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

EpisodeTally run_episodes(SlideEnv& env, Policy& policy, const std::vector<Scene>& scenes,
                          uint64_t first_seed) {
  EpisodeTally t;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const EpisodeSummary e = run_episode(env, policy, scenes[i], first_seed + i);
    ++t.episodes;
    t.successes += e.success() ? 1 : 0;
    t.falls += e.end == EpisodeEnd::kFell ? 1 : 0;
    t.actions += e.actions;
  }
  return t;
}

}  // namespace flatslide
