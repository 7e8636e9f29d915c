// Configuration of the experience replay (train buffer B_t, demo buffer B_d,
// rate limiter, N-step returns). Plain data with documented defaults; YAML
// parsing is wired in common/config later. validate() is in replay_buffer.h.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flatslide {

struct ReplayConfig {
  // Train buffer caps. The oldest transitions are evicted (FIFO) when either
  // is exceeded. Bytes are approximate: approx_bytes() in transition.h
  // (about 0.2 KiB + 160 B per object and transition).
  std::size_t capacity_transitions = 200000;        // transitions
  std::size_t capacity_bytes = std::size_t{512} << 20;  // bytes (512 MiB)

  // Fraction of every training batch drawn from the demo buffer B_d, in
  // [0, 1] (MixedSampler). The rest comes from the train buffer B_t.
  double demo_fraction = 0.25;

  // Rate limiter of the train buffer (rate_limiter.h): samples drawn per
  // transition inserted, on average. 0 switches the ratio off (only
  // min_size_to_sample is enforced).
  double samples_per_insert = 8.0;
  // How far (in samples) the sample count may run ahead of or behind the
  // ratio before sampling or inserting blocks. Must be at least
  // max(1, samples_per_insert) / 2; a caller that samples batches of B and
  // inserts chunks of C transitions needs 2 * tolerance >= B +
  // samples_per_insert * C, or it can block itself.
  double samples_per_insert_tolerance = 2048.0;     // samples
  // Sampling is blocked until the train buffer holds this many transitions.
  // At least 1 and at most capacity_transitions.
  std::size_t min_size_to_sample = 1000;            // transitions

  // N-step returns: a transition spans up to n_step env steps (>= 1) and
  // carries sum_i gamma^i r_i and discount gamma^n (0 when terminal).
  int n_step = 3;  // 3: the setting of the best measured runs (docs/learning.md)
  double gamma = 0.95;                              // in [0, 1]

  // Seed of the buffers' sampling generators (the train buffer uses seed,
  // the demo buffer seed + 1).
  uint64_t seed = 1;
};

}  // namespace flatslide
