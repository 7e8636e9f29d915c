#include "flatslide/scenegen_rng.h"

#include <algorithm>

namespace flatslide {

double SceneRng::uniform01() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double SceneRng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

size_t SceneRng::index(size_t n) {
  const auto i = static_cast<size_t>(uniform01() * static_cast<double>(n));
  return std::min(i, n - 1);
}

uint64_t derive_seed(uint64_t base, uint64_t index) {
  uint64_t z = base + index * 0x9E3779B97F4A7C15ULL + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace flatslide
