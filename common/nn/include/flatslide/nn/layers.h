// Fully connected layer and element-wise / normalisation layers. All follow
// the Layer contract (layer.h): one sample per column, gradients accumulate.
#pragma once

#include "flatslide/nn/layer.h"

namespace flatslide::nn {

// y = W x + b, W: out x in (row-major), b: out. Parameters "weight" {out,in}
// and "bias" {out}. init: W, b ~ U(-1/sqrt(in), 1/sqrt(in)).
template <typename T>
class Linear final : public Layer<T> {
 public:
  Linear(int in, int out);
  CMap<T> forward(const CRef<T>& x) override;
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true) override;
  void params(const std::string& prefix, std::vector<ParamView<T>>& out) override;
  void init(std::mt19937_64& rng) override;
  std::string describe() const override;
  int in_dim() const override { return in_; }
  int out_dim() const override { return out_; }

 private:
  int in_, out_;
  RowMat<T> w_, dw_;
  Vec<T> b_, db_;
  const T* x_ = nullptr;  // last forward input (in x batch, outer stride x_stride_)
  Eigen::Index x_stride_ = 0, batch_ = 0;
  Buffer<T> y_, dx_;
};

// y = max(x, 0); the derivative at exactly 0 is taken as 0.
template <typename T>
class ReLU final : public Layer<T> {
 public:
  explicit ReLU(int dim) : dim_(dim) {}
  CMap<T> forward(const CRef<T>& x) override;
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true) override;
  std::string describe() const override;
  int in_dim() const override { return dim_; }
  int out_dim() const override { return dim_; }

 private:
  int dim_;
  Eigen::Index batch_ = 0;
  Buffer<T> y_, dx_;
};

// y = tanh(x).
template <typename T>
class Tanh final : public Layer<T> {
 public:
  explicit Tanh(int dim) : dim_(dim) {}
  CMap<T> forward(const CRef<T>& x) override;
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true) override;
  std::string describe() const override;
  int in_dim() const override { return dim_; }
  int out_dim() const override { return dim_; }

 private:
  int dim_;
  Eigen::Index batch_ = 0;
  Buffer<T> y_, dx_;
};

// Per sample (per column): y = gamma * (x - mean) / sqrt(var + eps) + beta,
// mean and biased variance over the dim features. Parameters "weight"
// (gamma) {dim}, init 1, and "bias" (beta) {dim}, init 0.
template <typename T>
class LayerNorm final : public Layer<T> {
 public:
  explicit LayerNorm(int dim, double eps = 1e-5);
  CMap<T> forward(const CRef<T>& x) override;
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true) override;
  void params(const std::string& prefix, std::vector<ParamView<T>>& out) override;
  void init(std::mt19937_64& rng) override;
  std::string describe() const override;
  int in_dim() const override { return dim_; }
  int out_dim() const override { return dim_; }

 private:
  int dim_;
  T eps_;
  Vec<T> gamma_, beta_, dgamma_, dbeta_;
  Eigen::Index batch_ = 0;
  Buffer<T> xhat_, y_, dx_, inv_std_, dxhat_;
};

}  // namespace flatslide::nn
