#include "flatslide/behaviour_clone.h"

#include <cmath>
#include <numbers>

namespace flatslide {

CloneResult behaviour_clone(const std::vector<CloneSample>& samples, double weight) {
  CloneResult r;
  r.grad.resize(samples.size());
  if (samples.empty() || weight <= 0) return r;
  constexpr float kPi = std::numbers::pi_v<float>;
  const float w = float(weight) / float(samples.size());
  for (size_t b = 0; b < samples.size(); ++b) {
    const CloneSample& s = samples[b];
    if (!s.unfiltered && !(s.q_stored > s.q_policy)) continue;
    ++r.cloned;
    const float e_d = s.a_d - s.stored_d;
    const float e_theta = kPi * (s.a_theta - s.stored_theta);
    r.loss += w * (e_d * e_d + 2 - 2 * std::cos(e_theta));
    r.grad[b].d_a_d = w * 2 * e_d;
    r.grad[b].d_a_theta = w * 2 * kPi * std::sin(e_theta);
  }
  return r;
}

}  // namespace flatslide
