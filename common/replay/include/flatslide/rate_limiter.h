// Samples-per-insert rate limiting after Reverb's RateLimiter: pure logic on
// three counters, no threads, no waiting. Callers decide what to do when a
// call is not allowed now (wait for the other side, reply "retry later").
//
// Contract, with I inserts, D deletes (evictions), S samples so far, SPI =
// samples_per_insert, E = tolerance (samples), M = min_size_to_sample:
//   size = I - D.
//   can_insert(n): true while size + n <= M (filling up is never blocked);
//     otherwise true iff (I + n) * SPI - S <= M * SPI + E, i.e. the samples
//     have not fallen more than E behind the ratio.
//   can_sample(n): false while size < M; otherwise true iff
//     I * SPI - S - n >= M * SPI - E, i.e. the samples would not run more
//     than E ahead of the ratio.
// So once M items are in, S stays within SPI * (I - M) +- E (plus one call's
// n), whatever order the calls come in. With SPI = 0 there is no ratio: only
// the minimum size holds sampling back and inserts are always allowed.
//
// Not thread-safe; the owner serialises calls (a service wraps it in its
// mutex together with the buffer).
#pragma once

#include <cstdint>
#include <string>

namespace flatslide {

struct RateLimiterConfig {
  double samples_per_insert = 8.0;   // samples per insert; 0 = no ratio
  double tolerance = 2048.0;         // samples, E above; >= max(1, SPI) / 2
  int64_t min_size_to_sample = 1000; // items, M above; >= 1
};

// Empty when valid, else a sentence naming the bad field.
std::string validate(const RateLimiterConfig& config);

struct RateLimiterCounters {
  int64_t inserts = 0;
  int64_t deletes = 0;
  int64_t samples = 0;
};

class RateLimiter {
 public:
  // Throws std::invalid_argument naming the field when validate(config) fails.
  explicit RateLimiter(const RateLimiterConfig& config);

  // Whether n more inserts / samples keep the contract above. n >= 0.
  bool can_insert(int64_t n) const;
  bool can_sample(int64_t n) const;

  // Bookkeeping; they do not check can_*() (the owner does).
  void on_insert(int64_t n) { counters_.inserts += n; }
  void on_delete(int64_t n) { counters_.deletes += n; }
  void on_sample(int64_t n) { counters_.samples += n; }

  const RateLimiterConfig& config() const { return config_; }
  const RateLimiterCounters& counters() const { return counters_; }
  // For restoring a snapshot. Throws std::invalid_argument when a counter is
  // negative or deletes exceed inserts.
  void set_counters(const RateLimiterCounters& counters);
  int64_t size() const { return counters_.inserts - counters_.deletes; }

 private:
  RateLimiterConfig config_;
  RateLimiterCounters counters_;
};

}  // namespace flatslide
