// Q-filtered behaviour cloning (Nair et al. 2018, "Overcoming exploration in
// reinforcement learning with demonstrations"), the term PerObjectTd3Agent adds to
// its actor loss (per_object_td3_agent.h). Plain arrays, no networks: testable alone.
//
// For sample b with policy action a_b = (a_d, a_theta) (action units,
// per_object_td3_agent.h) at its executed object and stored action s_b:
//   loss_b = [q_stored_b > q_policy_b] * ((a_d - s_d)^2 + |e^{i pi a_theta} - e^{i pi s_theta}|^2)
// ([.] is 1 for a sample marked unfiltered)
// The angle term is 2 - 2 cos(pi (a_theta - s_theta)): zero at equal angles,
// continuous across theta = +-pi. Total: weight / B * sum_b loss_b.
#pragma once

#include <vector>

namespace flatslide {

struct CloneSample {
  float a_d, a_theta;            // the policy's action
  float stored_d, stored_theta;  // the replayed action
  float q_stored, q_policy;      // Q1 of each (same state, same object)
  bool unfiltered = false;       // cloned whatever the Q filter says (a demonstration row)
};

struct CloneGradient {
  float d_a_d = 0, d_a_theta = 0;  // d loss / d (a_d, a_theta)
};

struct CloneResult {
  double loss = 0;
  int cloned = 0;                  // samples that passed the Q filter
  std::vector<CloneGradient> grad; // one per sample (zero where filtered out)
};

// `weight` >= 0; an empty `samples` gives loss 0.
CloneResult behaviour_clone(const std::vector<CloneSample>& samples, double weight);

}  // namespace flatslide
