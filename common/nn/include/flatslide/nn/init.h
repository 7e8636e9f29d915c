// Deterministic, portable initialisation. std::uniform_real_distribution is
// implementation-defined, so values are derived from raw std::mt19937_64
// draws (whose sequence the standard fixes) by explicit arithmetic: the same
// seed gives bit-identical weights on every conforming platform.
#pragma once

#include <cstdint>
#include <random>

namespace flatslide::nn {

// [0, 1): the top 53 bits of one draw, times 2^-53 (exact in double).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// data[i] = T((2 * uniform01 - 1) * bound) for i = 0..n-1, in order: one
// draw per element, computed in double and rounded to T once.
template <typename T>
void fill_uniform(T* data, int64_t n, double bound, std::mt19937_64& rng) {
  for (int64_t i = 0; i < n; ++i) {
    data[i] = static_cast<T>((2.0 * uniform01(rng) - 1.0) * bound);
  }
}

}  // namespace flatslide::nn
