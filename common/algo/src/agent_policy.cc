#include "flatslide/agent_policy.h"

#include "flatslide/act_veto.h"

namespace flatslide {

void AgentPolicy::begin_episode(const SlideEnv& /*env*/, uint64_t episode_seed) {
  rng_.seed(episode_seed);
}

SlideAction AgentPolicy::act(const SlideEnv& env) {
  const int n = static_cast<int>(env.states().size());
  columns_.resize(static_cast<size_t>(n) * obs_.object_dim());
  obs_.build(env.scene(), env.states(), columns_.data());
  last_ = agent_.act(columns_.data(), n, explore_, rng_, make_act_veto(env, agent_));
  if (last_.object < 0) return {0, 0.0, 0.0};  // nothing slidable: a wasted step
  return agent_.to_slide(last_);
}

}  // namespace flatslide
