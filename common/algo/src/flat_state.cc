// FlatStateBuilder and build_flat_batch (flat_state.h).
#include "flatslide/flat_state.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace flatslide {

FlatStateBuilder::FlatStateBuilder(ObservationBuilder& observations, int max_objects)
    : obs_(observations), max_objects_(max_objects), slot_dim_(observations.object_dim() + 1) {
  if (max_objects < 1) throw std::invalid_argument("max_objects must be at least 1");
}

int FlatStateBuilder::pad(int n, float* out, float* slidable) const {
  if (n > max_objects_) {
    throw std::invalid_argument("a state of " + std::to_string(n) +
                                " objects does not fit max_objects " +
                                std::to_string(max_objects_));
  }
  const int od = obs_.object_dim();
  std::fill(out, out + dim(), 0.0f);
  std::fill(slidable, slidable + max_objects_, 0.0f);
  for (int j = 0; j < n; ++j) {
    const float* col = columns_.data() + static_cast<size_t>(j) * od;
    std::copy(col, col + od, out + static_cast<size_t>(j) * slot_dim_);
    out[static_cast<size_t>(j) * slot_dim_ + od] = 1.0f;  // presence
    slidable[j] = ObservationBuilder::slidable(col) ? 1.0f : 0.0f;
  }
  return n;
}

int FlatStateBuilder::build(const Scene& scene, const std::vector<ObjectState>& states,
                            float* out, float* slidable) {
  const int n = static_cast<int>(states.size());
  if (n > max_objects_) return pad(n, out, slidable);  // throws
  columns_.resize(static_cast<size_t>(n) * obs_.object_dim());
  obs_.build(scene, states, columns_.data());
  return pad(n, out, slidable);
}

int FlatStateBuilder::build(const StateRecord& state, float* out, float* slidable) {
  return build(to_scene(state), states(state), out, slidable);
}

namespace {
// The raw primitive of a transition: its press, or the slide as a press at
// the slid object's centroid (what the simulator's slide does).
PressAction primitive_of(const Transition& t) {
  if (t.action.is_press) return t.action.press;
  const ObjectRecord& o = t.state.objects.at(t.action.chosen.object);
  return {{o.pose.x, o.pose.y}, t.action.chosen.distance, t.action.chosen.angle};
}
}  // namespace

void build_flat_batch(FlatStateBuilder& flat, const std::vector<Transition>& transitions,
                      FlatBatch& out) {
  const int b = static_cast<int>(transitions.size());
  const int k = flat.max_objects();
  out.s.resize(flat.dim(), b);
  out.s_next.resize(flat.dim(), b);
  out.slidable.resize(k, b);
  out.slidable_next.resize(k, b);
  out.present.setZero(k, b);
  out.executed.resize(b);
  out.primitive.resize(b);
  out.half_table.resize(b);
  out.reward.resize(b);
  out.discount.resize(b);
  for (int i = 0; i < b; ++i) {
    const Transition& t = transitions[i];
    const int n = flat.build(t.state, out.s.col(i).data(), out.slidable.col(i).data());
    flat.build(t.next, out.s_next.col(i).data(), out.slidable_next.col(i).data());
    out.present.col(i).head(n).setOnes();
    out.executed[i] = t.action.chosen.object;
    out.primitive[i] = primitive_of(t);
    out.half_table[i] = {0.5 * t.state.table.size_x, 0.5 * t.state.table.size_y};
    out.reward[i] = static_cast<float>(t.n_step_return);
    out.discount[i] = static_cast<float>(t.discount);
  }
}

}  // namespace flatslide
