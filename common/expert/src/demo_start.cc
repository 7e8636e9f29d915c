#include "flatslide/demo_start.h"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "flatslide/random.h"

namespace flatslide {

std::optional<DemoStart> demonstration_start(SlideEnv& env, ScriptedExpert& expert,
                                             const Scene& scene, uint64_t seed, int max_back) {
  env.reset(scene);
  expert.begin_episode(env, seed);
  std::vector<SimState> states;  // states[i]: before the expert's action i
  while (!env.done()) {
    states.push_back(env.save());
    env.step(expert.act(env));
  }
  const int actions = static_cast<int>(states.size());
  if (env.end() != EpisodeEnd::kSuccess || actions < 2) return std::nullopt;
  std::mt19937_64 rng(seed ^ 0xD5A7'0000'0000'0001ull);
  const int most = std::min(actions - 1, std::max(1, max_back));
  const int back = 1 + static_cast<int>(uniform_index(rng, static_cast<uint64_t>(most)));
  DemoStart start;
  start.state = std::move(states[static_cast<size_t>(actions - back)]);
  start.expert_actions = actions;
  start.actions_before_end = back;
  return start;
}

}  // namespace flatslide
