#include "flatslide/mixed_sampler.h"

#include <cmath>
#include <stdexcept>

namespace flatslide {

MixedSampler::MixedSampler(ReplayBuffer& train, ReplayBuffer& demo, double demo_fraction)
    : train_(train), demo_(demo), fraction_(demo_fraction) {
  if (!(demo_fraction >= 0 && demo_fraction <= 1)) {
    throw std::invalid_argument("demo_fraction " + std::to_string(demo_fraction) +
                                " is outside [0, 1]");
  }
}

BatchSplit MixedSampler::split(std::size_t batch) const {
  if (demo_.empty()) return {0, batch};
  if (train_.empty()) return {batch, 0};
  const double share = carry_ + fraction_ * static_cast<double>(batch);
  // The tiny epsilon keeps e.g. 0.1 * 10 from flooring to 0 through rounding.
  std::size_t demo = static_cast<std::size_t>(std::floor(share + 1e-9));
  if (demo > batch) demo = batch;
  return {demo, batch - demo};
}

bool MixedSampler::can_sample(std::size_t batch) const {
  const BatchSplit s = split(batch);
  const bool demo_ok = s.demo == 0 || demo_.can_sample(static_cast<int64_t>(s.demo));
  const bool train_ok = s.train == 0 || train_.can_sample(static_cast<int64_t>(s.train));
  return demo_ok && train_ok;
}

BatchSplit MixedSampler::sample(std::size_t batch, std::vector<Transition>& out) {
  if (!can_sample(batch)) {
    throw std::logic_error("MixedSampler::sample: a batch of " + std::to_string(batch) +
                           " is not allowed now");
  }
  const BatchSplit s = split(batch);
  if (!demo_.empty() && !train_.empty()) {
    const double share = carry_ + fraction_ * static_cast<double>(batch);
    carry_ = std::max(0.0, share - static_cast<double>(s.demo));
  }
  out.resize(batch);
  if (s.demo > 0) demo_.sample(s.demo, out, 0);
  if (s.train > 0) train_.sample(s.train, out, s.demo);
  return s;
}

void MixedSampler::set_carry(double carry) {
  if (!(carry >= 0 && carry < 1)) {
    throw std::invalid_argument("carry " + std::to_string(carry) + " is outside [0, 1)");
  }
  carry_ = carry;
}

}  // namespace flatslide
