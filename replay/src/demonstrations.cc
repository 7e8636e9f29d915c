#include "flatslide/demonstrations.h"

#include "flatslide/expert.h"
#include "flatslide/recorder.h"
#include "flatslide/scenegen.h"

namespace flatslide {

std::vector<Transition> expert_demonstrations(const AppConfig& app,
                                              const CurriculumConfig& curriculum, int episodes,
                                              int n_step, double gamma, uint64_t seed,
                                              DemonstrationSummary* summary) {
  SlideEnv env(EnvConfig{app.sim, app.task, app.reward});
  ScriptedExpert expert;
  EpisodeRecorder recorder(n_step, gamma);
  const CurriculumController rule(curriculum, seed);
  const int counts = curriculum.max_objects - curriculum.min_objects + 1;
  std::vector<Transition> out;
  DemonstrationSummary s;
  for (int i = 0; i < episodes; ++i) {
    const int objects = curriculum.min_objects + i % counts;
    const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, objects,
                                     rule.targets_for(objects), derive_seed(seed, i));
    env.reset(scene);
    recorder.begin(env, {static_cast<uint64_t>(i), /*actor_id=*/0, false});
    expert.begin_episode(env, static_cast<uint64_t>(i));
    while (!env.done()) {
      const SlideAction a = expert.act(env);
      recorder.observe(a, env.step(a));
    }
    s.successes += env.end() == EpisodeEnd::kSuccess ? 1 : 0;
    for (Transition& t : recorder.transitions()) out.push_back(std::move(t));
    recorder.clear_output();
  }
  s.episodes = episodes;
  s.transitions = out.size();
  if (summary) *summary = s;
  return out;
}

}  // namespace flatslide
