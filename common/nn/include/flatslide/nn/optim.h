// Optimisation: Adam, global gradient-norm clipping, target-network updates,
// and the mean-squared-error loss. Not thread-safe; no allocation per step.
#pragma once

#include <cstdint>
#include <vector>

#include "flatslide/nn/sequential.h"

namespace flatslide::nn {

struct AdamConfig {
  double lr = 3e-4;           // learning rate, > 0
  double beta1 = 0.9;         // first-moment decay, in [0, 1)
  double beta2 = 0.999;       // second-moment decay, in [0, 1)
  double eps = 1e-8;          // added to sqrt of the corrected second moment, > 0
  double weight_decay = 0.0;  // decoupled (AdamW): p *= 1 - lr * weight_decay, >= 0
};

// Bias-corrected Adam over a fixed set of tensors (e.g. net.params()):
//   m = b1 m + (1-b1) g;  v = b2 v + (1-b2) g^2;  t += 1
//   p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)
// (the PyTorch formula). Moments start at zero; step 0 means never stepped.
template <typename T>
class Adam {
 public:
  // Throws std::invalid_argument on a config value out of range.
  Adam(std::vector<ParamView<T>> params, const AdamConfig& config);

  // One update from the current gradients (which it leaves untouched).
  void step();

  const AdamConfig& config() const { return config_; }
  void set_lr(double lr);
  int64_t steps() const { return t_; }
  const std::vector<ParamView<T>>& params() const { return params_; }

  // State for serialisation: moment i belongs to params()[i] (same size).
  const Vec<T>& first_moment(size_t i) const { return m_.at(i); }
  const Vec<T>& second_moment(size_t i) const { return v_.at(i); }
  // Restores the state; throws std::invalid_argument if a size differs or
  // steps < 0. All-or-nothing.
  void set_state(int64_t steps, const std::vector<Vec<T>>& first,
                 const std::vector<Vec<T>>& second);

 private:
  std::vector<ParamView<T>> params_;
  AdamConfig config_;
  std::vector<Vec<T>> m_, v_;
  int64_t t_ = 0;
};

// Euclidean norm of all gradients together (accumulated in double).
template <typename T>
double grad_norm(const std::vector<ParamView<T>>& params);

// Global clipping: if the total gradient norm exceeds max_norm (> 0), scales
// every gradient by max_norm / (norm + 1e-6). Returns the norm before
// clipping; a non-finite norm is returned without scaling (the caller should
// skip the step).
template <typename T>
double clip_grad_norm(const std::vector<ParamView<T>>& params, double max_norm);

// Polyak update of a target network: target = tau * source + (1 - tau) *
// target, for every parameter. tau in [0, 1]; tau = 1 copies. Throws
// std::invalid_argument if the architectures (describe()) differ or tau is
// out of range.
template <typename T>
void soft_update(Sequential<T>& target, const Sequential<T>& source, double tau);

// Mean squared error over all elements: returns mean((pred - target)^2) and
// writes dL/dpred = 2 (pred - target) / N into grad (resized to pred's shape;
// allocates only when that shape changes).
template <typename T>
T mse_loss(const CRef<T>& pred, const CRef<T>& target, Mat<T>& grad);

}  // namespace flatslide::nn
