// The policy interface: anything that picks the next sliding primitive of an
// episode (the scripted expert, the random baseline, learned policies).
#pragma once

#include <cstdint>
#include <string_view>

#include "flatslide/env.h"

namespace flatslide {

class Policy {
 public:
  virtual ~Policy() = default;

  // Called once before the first act() of an episode, after env.reset().
  // A stochastic policy reseeds its generator from `episode_seed` here, so an
  // episode's actions depend only on the scene and this seed.
  virtual void begin_episode(const SlideEnv& env, uint64_t episode_seed) = 0;

  // The next primitive (k, d, theta) for the env's current state: k an object
  // index, d in metres, theta in radians in the table frame. Precondition:
  // !env.done(). Never throws for a valid env; an action the simulator
  // rejects is the policy's (wasted) choice.
  virtual SlideAction act(const SlideEnv& env) = 0;

  // Short stable name for reports, e.g. "expert", "random".
  virtual std::string_view name() const = 0;
};

}  // namespace flatslide
