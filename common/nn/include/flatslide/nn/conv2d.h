// Small 2-D convolution by im2col + one GEMM over the whole batch, for
// 16-32 px mask images. Follows the Layer contract (layer.h).
//
// Shapes: input per column C*H*W (channel-major, then row-major: index
// c*H*W + y*W + x), output per column OC*OH*OW in the same layout, with
// OH = (H + 2*pad - k) / stride + 1 (likewise OW). Zero padding.
// Parameters "weight" {OC, C, k, k} and "bias" {OC};
// init: U(-1/sqrt(C*k*k), 1/sqrt(C*k*k)).
#pragma once

#include "flatslide/nn/layer.h"

namespace flatslide::nn {

struct Conv2dShape {
  int in_channels = 1;
  int height = 16;
  int width = 16;
  int out_channels = 8;
  int kernel = 3;
  int stride = 1;
  int pad = 1;
  int out_height() const { return (height + 2 * pad - kernel) / stride + 1; }
  int out_width() const { return (width + 2 * pad - kernel) / stride + 1; }
};

template <typename T>
class Conv2d final : public Layer<T> {
 public:
  // Throws std::invalid_argument if a dimension is non-positive or the
  // kernel does not fit the padded image.
  explicit Conv2d(const Conv2dShape& s);
  CMap<T> forward(const CRef<T>& x) override;
  CMap<T> backward(const CRef<T>& dy, bool need_dx = true) override;
  void params(const std::string& prefix, std::vector<ParamView<T>>& out) override;
  void init(std::mt19937_64& rng) override;
  std::string describe() const override;
  int in_dim() const override;
  int out_dim() const override;
  const Conv2dShape& shape() const { return s_; }

 private:
  void im2col(const CRef<T>& x);
  void col2im(MatMap<T> dx);

  Conv2dShape s_;
  int patch_;         // C * k * k
  int positions_;     // OH * OW
  RowMat<T> w_, dw_;  // OC x patch
  Vec<T> b_, db_;
  Eigen::Index batch_ = 0;
  Buffer<T> cols_;  // patch x (batch * positions), column b*P + p
  Buffer<T> out_;   // OC x (batch * positions)
  Buffer<T> y_, dyp_, dcols_, dx_;
};

}  // namespace flatslide::nn
