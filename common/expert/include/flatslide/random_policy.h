// The uniform random baseline: a random slidable object, d uniform in
// [d_min, d_max] (SimConfig::primitive), theta uniform in [-pi, pi).
#pragma once

#include <cstdint>
#include <random>

#include "flatslide/policy.h"

namespace flatslide {

// Deterministic: begin_episode(env, s) then act() gives the same actions for
// the same s and states. Draws use explicit transforms of std::mt19937_64
// (not std:: distributions), so they agree across standard libraries.
// Not thread-safe.
class RandomPolicy : public Policy {
 public:
  explicit RandomPolicy(uint64_t seed = 1) : engine_(seed) {}

  void begin_episode(const SlideEnv& env, uint64_t episode_seed) override;
  // When no object is slidable, returns object 0 with d = d_min (the env
  // rejects it; a wasted step).
  SlideAction act(const SlideEnv& env) override;
  std::string_view name() const override { return "random"; }

 private:
  double uniform01();
  std::mt19937_64 engine_;
};

}  // namespace flatslide
