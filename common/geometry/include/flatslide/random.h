// Portable random draws from std::mt19937_64 (explicit transforms, not the
// implementation-defined std:: distributions), for reproducible runs.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace flatslide {

// Uniform in [0, 1) from the top 53 bits.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform index in [0, n), n > 0.
inline size_t uniform_index(std::mt19937_64& rng, size_t n) {
  return static_cast<size_t>(uniform01(rng) * static_cast<double>(n)) % n;
}

// Standard normal (Box-Muller; one draw per call, two uniforms).
inline double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace flatslide
