// Which stored item a sample takes: the replay's swappable sampling policy
// (after Reverb's selectors/interface.h). A ReplayBuffer receives one
// through its constructor. Removal is always FIFO (the buffer's ring).
//
// Positions count from the oldest stored item (0) to the newest (size - 1).
// A selector with state of its own (priorities) would add insert/remove
// hooks and a snapshot here; the uniform one needs none.
#pragma once

#include <cstddef>
#include <string_view>

#include "flatslide/replay_rng.h"

namespace flatslide {

class Selector {
 public:
  virtual ~Selector() = default;
  // The position in [0, size) of the item to sample, using only `rng` for
  // randomness (so a saved generator state reproduces the choices).
  // Precondition: size >= 1.
  virtual std::size_t select(std::size_t size, ReplayRng& rng) = 0;
  // Short stable name, e.g. "uniform".
  virtual std::string_view name() const = 0;
};

// Every stored item with probability 1 / size, with replacement.
class UniformSelector final : public Selector {
 public:
  std::size_t select(std::size_t size, ReplayRng& rng) override {
    return static_cast<std::size_t>(rng.below(size));
  }
  std::string_view name() const override { return "uniform"; }
};

}  // namespace flatslide
