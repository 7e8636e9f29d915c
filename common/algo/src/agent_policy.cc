#include "flatslide/agent_policy.h"

#include "flatslide/act_lookahead.h"

namespace flatslide {

void AgentPolicy::begin_episode(const SlideEnv& /*env*/, uint64_t episode_seed) {
  rng_.seed(episode_seed);
}

SlideAction AgentPolicy::act(const SlideEnv& env) {
  last_ = choose_action(agent_, obs_, env, explore_, rng_, columns_);
  if (last_.object < 0) return {0, 0.0, 0.0};  // nothing slidable: a wasted step
  return agent_.to_slide(last_);
}

}  // namespace flatslide
