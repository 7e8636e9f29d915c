// Deterministic random numbers for the scene generators.
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but the
// std:: distributions are not (their algorithms differ between standard
// libraries). SceneRng therefore maps raw engine output through explicit,
// documented transforms, so a seed gives the same scene on any platform.
// Not thread-safe: one SceneRng per thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace flatslide {

class SceneRng {
 public:
  explicit SceneRng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 53 bits of one engine draw times 2^-53.
  double uniform01();
  // Uniform in [lo, hi): lo + (hi - lo) * uniform01().
  double uniform(double lo, double hi);
  // Uniform integer in [0, n): floor(uniform01() * n). Precondition: n > 0.
  size_t index(size_t n);
  // The underlying engine, for callers that need raw 64-bit draws.
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

// SplitMix64 finaliser of (base + index): independent-looking seeds for the
// scenes of a suite, scene i drawn with derive_seed(suite_seed, i).
uint64_t derive_seed(uint64_t base, uint64_t index);

}  // namespace flatslide
