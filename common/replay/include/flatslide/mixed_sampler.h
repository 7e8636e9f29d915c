// Training batches mixing the train buffer B_t and the demo buffer B_d
// (Algorithm 1): a configured fraction of every batch comes from B_d.
//
// Split of a batch of B: n_demo = floor(carry + fraction * B), carry keeps
// the remainder, n_train = B - n_demo. Over K batches the demo count is
// within 1 of fraction * K * B (deterministic, no randomness of its own;
// well inside the binomial spread of independent draws). Fallbacks: an
// empty B_d gives the whole batch to B_t and an empty B_t the whole batch to
// B_d; the carry is then left as it was. Batch order: the n_demo demo
// transitions first, then the train ones.
//
// Each buffer's rate limiter counts the samples drawn from it, so the train
// buffer's samples_per_insert counts train samples only: a learner drawing
// batches with demo_fraction f draws samples_per_insert / (1 - f) samples
// in all per train insert. Not
// thread-safe; it borrows the buffers, which must outlive it.
#pragma once

#include <cstddef>
#include <vector>

#include "flatslide/replay_buffer.h"

namespace flatslide {

struct BatchSplit {
  std::size_t demo = 0;
  std::size_t train = 0;
};

class MixedSampler {
 public:
  // Throws std::invalid_argument unless demo_fraction is in [0, 1].
  MixedSampler(ReplayBuffer& train, ReplayBuffer& demo, double demo_fraction);

  // The split the next batch of `batch` would have.
  BatchSplit split(std::size_t batch) const;
  // Whether both buffers allow their part of the next batch.
  bool can_sample(std::size_t batch) const;
  // Draws the next batch into `out` (resized to `batch`) and returns its
  // split. Throws std::logic_error when !can_sample(batch).
  BatchSplit sample(std::size_t batch, std::vector<Transition>& out);

  // The fractional demo share carried to the next batch, in [0, 1); saved
  // with a checkpoint to resume the exact sequence of splits.
  double carry() const { return carry_; }
  void set_carry(double carry);

 private:
  ReplayBuffer& train_;
  ReplayBuffer& demo_;
  double fraction_;
  double carry_ = 0;
};

}  // namespace flatslide
