// A bounded FIFO store of transitions with seeded sampling, a rate limiter
// and binary snapshots: the table under the in-process trainer and the
// replay service. Algorithm 1 uses two: the train buffer B_t and the demo
// buffer B_d (see train_buffer_options / demo_buffer_options and
// MixedSampler).
//
// Not thread-safe: the in-process trainer is single-threaded; a service
// holds one mutex around every call (reads included: sample() moves the
// generator and the counters).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <istream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatslide/rate_limiter.h"
#include "flatslide/replay_config.h"
#include "flatslide/replay_rng.h"
#include "flatslide/selector.h"
#include "flatslide/transition.h"

namespace flatslide {

struct BufferOptions {
  std::size_t capacity_transitions = 200000;       // transitions, >= 1
  std::size_t capacity_bytes = std::size_t{512} << 20;  // approx_bytes(), >= max_transition_bytes()
  RateLimiterConfig limiter;
  uint64_t seed = 1;                               // of the sampling generator
};

// Empty when valid, else a sentence naming the bad field (also checks that
// min_size_to_sample <= capacity_transitions, or sampling could never start).
std::string validate(const BufferOptions& options);
std::string validate(const ReplayConfig& config);

// B_t: the config's caps and rate limiter, seed = config.seed.
BufferOptions train_buffer_options(const ReplayConfig& config);
// B_d: the same caps, no ratio (samples_per_insert 0), sampling from the
// first transition on, seed = config.seed + 1.
BufferOptions demo_buffer_options(const ReplayConfig& config);
// A buffer that holds `n` transitions as they are (no ratio, no minimum),
// for writing and reading plain lists of transitions in the snapshot format
// (the replay service's queue, demonstration files).
BufferOptions plain_buffer_options(std::size_t n);

struct BufferStats {
  std::size_t size = 0;      // transitions stored
  std::size_t bytes = 0;     // sum of approx_bytes() of the stored ones
  int64_t inserts = 0;       // since construction (or the snapshot's start)
  int64_t samples = 0;       // transitions drawn, counting repeats
  int64_t evictions = 0;     // oldest transitions dropped by either cap
};

// A snapshot that cannot be read: the message names what is wrong.
class SnapshotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReplayBuffer {
 public:
  // Throws std::invalid_argument naming the field when validate(options)
  // fails or `selector` is null.
  explicit ReplayBuffer(const BufferOptions& options,
                        std::unique_ptr<Selector> selector = std::make_unique<UniformSelector>());

  // The rate limiter's verdicts (rate_limiter.h). can_sample is also false
  // when the buffer is empty.
  bool can_insert(int64_t n = 1) const { return limiter_.can_insert(n); }
  bool can_sample(int64_t n) const;

  // Stores `t` as the newest item, then evicts the oldest while the count or
  // byte cap is exceeded (never the new one: a valid transition always fits,
  // see validate(BufferOptions)). Throws std::invalid_argument with
  // validate(t)'s sentence for a bad transition (nothing changes), and
  // std::logic_error when !can_insert(1).
  void insert(Transition t);

  // Draws n transitions (with replacement, through the selector) and copies
  // them into out[offset, offset + n), resizing `out` to offset + n (copies
  // reuse the elements' storage, so a reused `out` stops allocating).
  // Throws std::logic_error when !can_sample(n).
  void sample(std::size_t n, std::vector<Transition>& out, std::size_t offset = 0);

  // Item at position i, 0 the oldest. Precondition: i < size().
  const Transition& at(std::size_t i) const { return items_[i]; }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  std::size_t bytes() const { return bytes_; }
  BufferStats stats() const;
  const BufferOptions& options() const { return options_; }
  const RateLimiter& limiter() const { return limiter_; }
  const ReplayRng& rng() const { return rng_; }

  // Snapshot (src/snapshot.cc), all integers little-endian:
  //   "FSREPLAY" (8 bytes), u32 version (3),
  //   limiter counters (3 x i64: inserts, deletes = evictions, samples),
  //   generator state (u32 length + text), u64 count,
  //   count records, u64 FNV-1a hash of every byte before it.
  // A version 3 record holds every field of flatslide/transition_fields.h:
  // state, next (each: FLATSLIDE_STATE_VALUES, u32 object count, per object
  // FLATSLIDE_OBJECT_VALUES then _FLAGS), then FLATSLIDE_TRANSITION_VALUES
  // and _FLAGS, each list in its order; doubles as their 8 raw bytes, int
  // and ShapeKind as i32, uint64 as u64, bools as u8, table.graspable as 4
  // x u8. save() always writes version 3, which builds older than it cannot
  // read. load() also reads versions 1 and 2 (src/snapshot_legacy.h: fields
  // in declaration order without reward.fall and reward.shaping; version 2
  // adds u8 is_press and, when set, the 4 x f64 press at the end of each
  // record); the fields they lack get their defaults (0, false).
  // save() throws std::runtime_error when the stream fails. load() replaces
  // contents, counters and generator state (the options stay this
  // buffer's; a snapshot larger than the caps loses its oldest items, as
  // evictions); it throws SnapshotError naming the problem (truncated, bad
  // magic, unsupported version, bad checksum, an invalid record and its
  // index) and then leaves the buffer unchanged.
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  void evict_over_caps();

  BufferOptions options_;
  std::unique_ptr<Selector> selector_;
  RateLimiter limiter_;
  ReplayRng rng_;
  std::deque<Transition> items_;
  std::size_t bytes_ = 0;
};

}  // namespace flatslide
