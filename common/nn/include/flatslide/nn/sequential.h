// A chain of layers, and an MLP builder. Same batch convention and
// forward/backward contract as Layer (layer.h): one sample per column;
// backward uses the state of the last forward and accumulates gradients.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/nn/layer.h"

namespace flatslide::nn {

template <typename T>
class Sequential {
 public:
  Sequential() = default;
  Sequential(Sequential&&) noexcept = default;
  Sequential& operator=(Sequential&&) noexcept = default;

  // Appends a layer; throws std::invalid_argument if its in_dim() differs
  // from the previous layer's out_dim().
  void add(std::unique_ptr<Layer<T>> layer);
  template <typename L, typename... Args>
  L& emplace(Args&&... args) {
    auto layer = std::make_unique<L>(std::forward<Args>(args)...);
    L& ref = *layer;
    add(std::move(layer));
    return ref;
  }

  // x: in_dim() x B; returns out_dim() x B (view valid until next forward).
  // Throws std::invalid_argument on a row-count mismatch or an empty net.
  // x must stay alive and unchanged until backward().
  CMap<T> forward(const CRef<T>& x);
  // dy: out_dim() x B of the last forward; returns dL/dx (in_dim() x B), or
  // an empty view with need_dx = false (skips the first layer's dx GEMM).
  // Throws std::invalid_argument on a shape mismatch.
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true);

  // Parameter tensors in layer order, named "<layer index>.<name>", e.g.
  // "0.weight". The views stay valid while the network lives (also across
  // moves of the Sequential).
  const std::vector<ParamView<T>>& params() const { return params_; }
  void zero_grad();
  // Deterministic initialisation: one std::mt19937_64(seed) walked through
  // the layers in order (see init.h).
  void init(uint64_t seed);
  // Layer descriptions joined by ';', e.g. "Linear(64,256);ReLU(256)": the
  // architecture id that serialisation checks.
  std::string describe() const;
  int64_t num_params() const;
  int in_dim() const;
  int out_dim() const;
  size_t size() const { return layers_.size(); }
  Layer<T>& layer(size_t i) { return *layers_.at(i); }

 private:
  std::vector<std::unique_ptr<Layer<T>>> layers_;
  std::vector<ParamView<T>> params_;
  Eigen::Index batch_ = -1;  // columns of the last forward
};

enum class Activation { kReLU, kTanh };

// in -> [Linear(h) (-> LayerNorm(h)) -> act] per hidden width -> Linear(out)
// (-> Tanh when tanh_output, for bounded actions).
struct MlpSpec {
  int in = 64;
  std::vector<int> hidden = {256, 256};
  int out = 1;
  Activation activation = Activation::kReLU;
  bool layer_norm = false;   // LayerNorm after each hidden Linear
  bool tanh_output = false;  // squash outputs to (-1, 1)
};

template <typename T>
Sequential<T> make_mlp(const MlpSpec& spec);

}  // namespace flatslide::nn
