#include "flatslide/demo_start.h"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "flatslide/random.h"

namespace flatslide {

std::optional<DemoStart> demonstration_start(SlideEnv& env, ScriptedExpert& expert,
                                             const Scene& scene, uint64_t seed, int max_back) {
  DemonstrationRun run;
  run.begin(env, expert, scene, seed, max_back);
  while (!run.step(env, expert)) {
  }
  return run.result(env);
}

void DemonstrationRun::begin(SlideEnv& env, ScriptedExpert& expert, const Scene& scene,
                             uint64_t seed, int max_back) {
  env.reset(scene);
  expert.begin_episode(env, seed);
  states_.clear();
  seed_ = seed;
  max_back_ = max_back;
}

bool DemonstrationRun::step(SlideEnv& env, ScriptedExpert& expert) {
  if (env.done()) return true;
  states_.push_back(env.save());
  env.step(expert.act(env));
  return env.done();
}

std::optional<DemoStart> DemonstrationRun::result(const SlideEnv& env) {
  const int actions = static_cast<int>(states_.size());
  if (env.end() != EpisodeEnd::kSuccess || actions < 2) return std::nullopt;
  std::mt19937_64 rng(seed_ ^ 0xD5A7'0000'0000'0001ull);
  const int most = std::min(actions - 1, std::max(1, max_back_));
  const int back = 1 + static_cast<int>(uniform_index(rng, static_cast<uint64_t>(most)));
  DemoStart start;
  start.state = std::move(states_[static_cast<size_t>(actions - back)]);
  start.expert_actions = actions;
  start.actions_before_end = back;
  states_.clear();
  return start;
}

}  // namespace flatslide
