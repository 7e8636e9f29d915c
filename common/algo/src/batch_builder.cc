#include "flatslide/batch_builder.h"

namespace flatslide {

void BatchBuilder::append_state(const StateRecord& state, std::vector<float>& cols,
                                std::vector<int>& offsets) {
  const int n = static_cast<int>(state.objects.size());
  const size_t start = cols.size();
  cols.resize(start + static_cast<size_t>(n) * obs_.object_dim());
  obs_.build(to_scene(state), states(state), cols.data() + start);
  offsets.push_back(offsets.back() + n);
}

void BatchBuilder::build(const std::vector<Transition>& transitions, AgentBatch& out) {
  const int b = static_cast<int>(transitions.size());
  cols_.clear();
  next_cols_.clear();
  out.offsets.assign(1, 0);
  out.offsets_next.assign(1, 0);
  out.executed.resize(b);
  out.reward.resize(b);
  out.discount.resize(b);
  out.action.resize(2, b);
  for (int i = 0; i < b; ++i) {
    const Transition& t = transitions[i];
    out.executed[i] = out.offsets.back() + t.action.chosen.object;
    append_state(t.state, cols_, out.offsets);
    append_state(t.next, next_cols_, out.offsets_next);
    agent_.encode(t.action.chosen.distance, t.action.chosen.angle, out.action(0, i),
                  out.action(1, i));
    out.reward[i] = static_cast<float>(t.n_step_return);
    out.discount[i] = static_cast<float>(t.discount);
  }
  const int dim = obs_.object_dim();
  out.x = Eigen::Map<const nn::Mat<float>>(cols_.data(), dim, out.offsets.back());
  out.x_next = Eigen::Map<const nn::Mat<float>>(next_cols_.data(), dim, out.offsets_next.back());
}

}  // namespace flatslide
