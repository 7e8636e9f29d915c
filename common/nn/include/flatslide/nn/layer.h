// Layer interface. See types.h for the batch convention (one sample per
// column). Contract of every layer:
// - forward(x) with x of in_dim() x B returns y of out_dim() x B, a view
//   into the layer's own buffer, valid until its next forward. The layer may
//   keep a pointer to x: x must stay alive and unchanged until backward().
// - backward(dy) with dy of out_dim() x B (the B of the last forward)
//   ACCUMULATES parameter gradients (call zero_grad() first) and returns
//   dL/dx (in_dim() x B), valid until the next backward. With
//   need_dx = false it may skip dx and return an empty view.
// - No allocation once a batch size has been seen. Not thread-safe.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "flatslide/nn/types.h"

namespace flatslide::nn {

template <typename T>
class Layer {
 public:
  virtual ~Layer() = default;
  virtual CMap<T> forward(const CRef<T>& x) = 0;
  virtual CMap<T> backward(const CRef<T>& dy, bool need_dx = true) = 0;
  // Appends this layer's parameter tensors, names prefixed by `prefix`.
  virtual void params(const std::string& prefix, std::vector<ParamView<T>>& out) {
    (void)prefix;
    (void)out;
  }
  // Deterministic initialisation from `rng` (see init.h).
  virtual void init(std::mt19937_64& rng) { (void)rng; }
  // "Linear(64,256)" style: type and shape, used as the architecture id.
  virtual std::string describe() const = 0;
  virtual int in_dim() const = 0;
  virtual int out_dim() const = 0;
};

}  // namespace flatslide::nn
