// The large-margin loss on the choice of object (Hester et al. 2018, "Deep
// Q-learning from demonstrations", J_E), the term PerObjectTd3Agent adds to
// its critic loss for demonstration rows (per_object_td3_agent.h). Plain
// arrays, no networks: testable alone.
//
// For demonstration row b with the expert's object k_E and action a_E, and
// the policy's proposals pi(s_b, o^k) for the other slidable objects k:
//   J_b = max(0, max_{k != k_E} Q(s_b, o^k, pi(s_b, o^k)) + margin - Q(s_b, o^{k_E}, a_E))
// Total: weight / R * sum_b J_b over the R rows (a row with no other
// slidable object counts with J_b = 0). The critic learns to rank the
// expert's object above every other by the margin, where TD targets alone
// never compare the objects of one state.
#pragma once

#include <vector>

namespace flatslide {

// One row: q[expert] is Q at the expert's object and action; q[first_other]
// .. q[first_other + others - 1] Q at the other objects' proposals.
struct MarginRow {
  int expert = 0;
  int first_other = 0;
  int others = 0;
};

struct MarginResult {
  double loss = 0;
  int active = 0;           // rows whose hinge is positive
  std::vector<float> grad;  // d loss / d q, one per entry of q
};

// `q` holds q_size values; weight >= 0, margin >= 0 (Q units).
MarginResult large_margin(const float* q, int q_size, const std::vector<MarginRow>& rows,
                          double margin, double weight);

}  // namespace flatslide
