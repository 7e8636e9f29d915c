// A learned PerObjectTd3Agent behind the Policy interface (expert/policy.h), so the
// same rollout, evaluation and picture code serves every policy.
#pragma once

#include <random>
#include <vector>

#include "flatslide/observation.h"
#include "flatslide/per_object_td3_agent.h"
#include "flatslide/policy.h"

namespace flatslide {

class AgentPolicy : public Policy {
 public:
  // Greedy unless `explore` is non-zero. Neither reference is owned.
  AgentPolicy(PerObjectTd3Agent& agent, ObservationBuilder& observations, Exploration explore = {})
      : agent_(agent), obs_(observations), explore_(explore) {}

  void begin_episode(const SlideEnv& env, uint64_t episode_seed) override;
  SlideAction act(const SlideEnv& env) override;
  std::string_view name() const override { return "ours"; }
  void set_exploration(const Exploration& e) { explore_ = e; }
  // The choice behind the last act() (object, units, Q values).
  const ActionChoice& last_choice() const { return last_; }

 private:
  PerObjectTd3Agent& agent_;
  ObservationBuilder& obs_;
  Exploration explore_;
  std::mt19937_64 rng_{1};
  std::vector<float> columns_;
  ActionChoice last_;
};

}  // namespace flatslide
