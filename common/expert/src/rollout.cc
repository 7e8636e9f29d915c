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

void tally_episode(EpisodeTally& t, const SlideEnv& env, int last_slid, const StepResult& last) {
  ++t.episodes;
  t.actions += env.steps();
  switch (env.end()) {
    case EpisodeEnd::kSuccess:
      ++t.successes;
      t.success_actions += env.steps();
      break;
    case EpisodeEnd::kStepLimit: ++t.step_limits; break;
    case EpisodeEnd::kFell: {
      ++t.falls;
      // A fall ends the episode, so every fallen object fell in the last step.
      const auto& objects = last.status.objects;
      bool target = false;
      for (const ObjectStatus& o : objects) target = target || (o.fell && o.target);
      t.falls_target += target ? 1 : 0;
      const bool pushed = last_slid >= 0 && size_t(last_slid) < objects.size() &&
                          objects[size_t(last_slid)].fell;
      t.falls_pushed += pushed ? 1 : 0;
      break;
    }
    default: break;
  }
}

EpisodeTally run_episodes(SlideEnv& env, Policy& policy, const std::vector<Scene>& scenes,
                          uint64_t first_seed) {
  EpisodeTally t;
  for (size_t i = 0; i < scenes.size(); ++i) {
    int slid = -1;
    StepResult last;
    run_episode(env, policy, scenes[i], first_seed + i,
                [&](const SlideAction& a, const StepResult& r) { slid = a.object, last = r; });
    tally_episode(t, env, slid, last);
  }
  return t;
}

}  // namespace flatslide
