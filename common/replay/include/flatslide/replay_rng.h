// The replay's random numbers: std::mt19937_64 with explicit transforms (no
// std:: distributions, whose output differs between standard libraries), so
// a seed gives the same samples everywhere and the state can be saved.
// Not thread-safe.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace flatslide {

class ReplayRng {
 public:
  explicit ReplayRng(uint64_t seed) : engine_(seed) {}

  uint64_t next() { return engine_(); }

  // Uniform in [0, n), unbiased: draws below 2^64 mod n are rejected so the
  // accepted range is a whole number of copies of [0, n). Precondition: n >= 1.
  uint64_t below(uint64_t n) {
    const uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const uint64_t x = engine_();
      if (x >= threshold) return x % n;
    }
  }

  // The engine's full state as text (the standard's operator<< format) and
  // back; set_state throws std::invalid_argument on malformed text.
  std::string state() const;
  void set_state(const std::string& text);

  bool operator==(const ReplayRng& other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace flatslide
