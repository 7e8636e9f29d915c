#include "flatslide/random_policy.h"

#include <numbers>
#include <vector>

namespace flatslide {

void RandomPolicy::begin_episode(const SlideEnv& /*env*/, uint64_t episode_seed) {
  engine_.seed(episode_seed);
}

// Top 53 bits of one draw times 2^-53: uniform in [0, 1).
double RandomPolicy::uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

SlideAction RandomPolicy::act(const SlideEnv& env) {
  const PrimitiveConfig& bounds = env.config().sim.primitive;
  const std::vector<bool> slidable = env.slidable();
  std::vector<int> choices;
  for (size_t i = 0; i < slidable.size(); ++i) {
    if (slidable[i]) choices.push_back(static_cast<int>(i));
  }
  if (choices.empty()) return {/*object=*/0, bounds.d_min, /*angle=*/0};
  const size_t pick = static_cast<size_t>(uniform01() * static_cast<double>(choices.size()));
  SlideAction a;
  a.object = choices[pick < choices.size() ? pick : choices.size() - 1];
  a.distance = bounds.d_min + (bounds.d_max - bounds.d_min) * uniform01();
  a.angle = -std::numbers::pi + 2 * std::numbers::pi * uniform01();
  return a;
}

}  // namespace flatslide
