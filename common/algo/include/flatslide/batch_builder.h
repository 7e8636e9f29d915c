// From stored transitions (compact states, replay/transition.h) to the
// network form of a minibatch (AgentBatch): observations rendered at sample
// time, actions encoded in the policy's units. Not thread-safe.
#pragma once

#include <vector>

#include "flatslide/observation.h"
#include "flatslide/per_object_td3_agent.h"
#include "flatslide/transition.h"

namespace flatslide {

class BatchBuilder {
 public:
  BatchBuilder(ObservationBuilder& observations, const PerObjectTd3Agent& agent)
      : obs_(observations), agent_(agent) {}
  // Fills `out` (reusing its storage) from `transitions`.
  void build(const std::vector<Transition>& transitions, AgentBatch& out);

 private:
  void append_state(const StateRecord& state, std::vector<float>& cols, std::vector<int>& offsets);

  ObservationBuilder& obs_;
  const PerObjectTd3Agent& agent_;
  std::vector<float> cols_, next_cols_;
};

}  // namespace flatslide
