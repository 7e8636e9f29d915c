// The fixed-size view of a state that the flat baselines (P-DQN, MP-DQN,
// ArbitraryTD3) need: max_objects slots, one per object index, each the
// object's observation column (observation.h) followed by a presence flag:
//   slot j = [column_j (object_dim floats); 1]   for j < n objects,
//   slot j = [0 ... 0; 0]                        for n <= j < max_objects.
// Padding is all zeros; padded slots are never slidable, so they are masked
// out of every argmax and every max of a target. More than max_objects
// objects is an error (std::invalid_argument naming both counts).
// FlatBatch / build_flat_batch: the same for a sampled minibatch.
#pragma once

#include <cstdint>
#include <vector>

#include "flatslide/nn/types.h"
#include "flatslide/observation.h"
#include "flatslide/transition.h"

namespace flatslide {

class FlatStateBuilder {
 public:
  // `observations` is not owned and must outlive this builder.
  FlatStateBuilder(ObservationBuilder& observations, int max_objects);
  int max_objects() const { return max_objects_; }
  int slot_dim() const { return slot_dim_; }                  // object_dim + 1
  int dim() const { return slot_dim_ * max_objects_; }        // floats per state
  // Writes dim() floats at `out` and max_objects() flags at `slidable`
  // (1 = a real, slidable object); returns the object count n.
  int build(const Scene& scene, const std::vector<ObjectState>& states, float* out,
            float* slidable);
  int build(const StateRecord& state, float* out, float* slidable);

 private:
  int pad(int n, float* out, float* slidable) const;

  ObservationBuilder& obs_;
  int max_objects_, slot_dim_;
  std::vector<float> columns_;
};

// A minibatch in flat form; actions as raw primitives (agents encode them).
struct FlatBatch {
  nn::Mat<float> s, s_next;                 // dim x B
  nn::Mat<float> slidable, slidable_next;   // max_objects x B, 1 = slidable real object
  nn::Mat<float> present;                   // max_objects x B, 1 = a real object in s
  std::vector<int> executed;                // B: slot slid (-1: a press that hit nothing)
  std::vector<PressAction> primitive;       // B: press point (m, table frame; the slid
                                            //   object's centroid for a slide), d m, theta rad
  std::vector<Vec2> half_table;             // B: table half sizes (m), for press units
  std::vector<float> reward;                // B: n-step return
  std::vector<float> discount;              // B: gamma^n, 0 when terminal
  int size() const { return static_cast<int>(reward.size()); }
};

// Fills `out` (reusing storage) from `transitions`.
void build_flat_batch(FlatStateBuilder& flat, const std::vector<Transition>& transitions,
                      FlatBatch& out);

}  // namespace flatslide
