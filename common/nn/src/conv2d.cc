#include "flatslide/nn/conv2d.h"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flatslide/nn/init.h"

namespace flatslide::nn {

template <typename T>
Conv2d<T>::Conv2d(const Conv2dShape& s) : s_(s) {
  if (s.in_channels <= 0 || s.height <= 0 || s.width <= 0 || s.out_channels <= 0 || s.kernel <= 0 ||
      s.stride <= 0 || s.pad < 0 || s.out_height() <= 0 || s.out_width() <= 0 ||
      s.height + 2 * s.pad < s.kernel || s.width + 2 * s.pad < s.kernel) {
    throw std::invalid_argument("Conv2d: invalid shape " + describe());
  }
  patch_ = s.in_channels * s.kernel * s.kernel;
  positions_ = s.out_height() * s.out_width();
  w_ = RowMat<T>::Zero(s.out_channels, patch_);
  dw_ = RowMat<T>::Zero(s.out_channels, patch_);
  b_ = Vec<T>::Zero(s.out_channels);
  db_ = Vec<T>::Zero(s.out_channels);
}

template <typename T>
int Conv2d<T>::in_dim() const {
  return s_.in_channels * s_.height * s_.width;
}

template <typename T>
int Conv2d<T>::out_dim() const {
  return s_.out_channels * positions_;
}

// cols(c*k*k + ky*k + kx, b*P + oy*OW + ox) = x(c, oy*stride - pad + ky, ...)
// or 0 outside the image.
template <typename T>
void Conv2d<T>::im2col(const CRef<T>& x) {
  MatMap<T> cols = cols_.shape(patch_, batch_ * positions_);
  const int k = s_.kernel, ow = s_.out_width(), oh = s_.out_height();
  for (Eigen::Index b = 0; b < batch_; ++b) {
    const T* img = x.col(b).data();
    for (int oy = 0; oy < oh; ++oy) {
      for (int ox = 0; ox < ow; ++ox) {
        T* dst = cols.col(b * positions_ + oy * ow + ox).data();
        for (int c = 0; c < s_.in_channels; ++c) {
          const T* plane = img + c * s_.height * s_.width;
          for (int ky = 0; ky < k; ++ky) {
            const int iy = oy * s_.stride - s_.pad + ky;
            const bool row_in = iy >= 0 && iy < s_.height;
            for (int kx = 0; kx < k; ++kx) {
              const int ix = ox * s_.stride - s_.pad + kx;
              *dst++ = (row_in && ix >= 0 && ix < s_.width) ? plane[iy * s_.width + ix] : T(0);
            }
          }
        }
      }
    }
  }
}

// The adjoint of im2col: scatter-adds dcols into dx.
template <typename T>
void Conv2d<T>::col2im(MatMap<T> dx) {
  MatMap<T> dcols = dcols_.view(patch_, batch_ * positions_);
  dx.setZero();
  const int k = s_.kernel, ow = s_.out_width(), oh = s_.out_height();
  for (Eigen::Index b = 0; b < batch_; ++b) {
    T* img = dx.col(b).data();
    for (int oy = 0; oy < oh; ++oy) {
      for (int ox = 0; ox < ow; ++ox) {
        const T* src = dcols.col(b * positions_ + oy * ow + ox).data();
        for (int c = 0; c < s_.in_channels; ++c) {
          T* plane = img + c * s_.height * s_.width;
          for (int ky = 0; ky < k; ++ky) {
            const int iy = oy * s_.stride - s_.pad + ky;
            const bool row_in = iy >= 0 && iy < s_.height;
            for (int kx = 0; kx < k; ++kx, ++src) {
              const int ix = ox * s_.stride - s_.pad + kx;
              if (row_in && ix >= 0 && ix < s_.width) plane[iy * s_.width + ix] += *src;
            }
          }
        }
      }
    }
  }
}

// One GEMM over the batch, then a transpose of (channel, sample*position)
// into the per-column (channel*position) layout.
template <typename T>
CMap<T> Conv2d<T>::forward(const CRef<T>& x) {
  assert(x.rows() == in_dim());
  batch_ = x.cols();
  im2col(x);
  MatMap<T> cols = cols_.view(patch_, batch_ * positions_);
  MatMap<T> out = out_.shape(s_.out_channels, batch_ * positions_);
  out.noalias() = w_ * cols;
  out.colwise() += b_;
  MatMap<T> y = y_.shape(out_dim(), batch_);
  for (Eigen::Index b = 0; b < batch_; ++b) {
    Eigen::Map<Mat<T>> yb(y.col(b).data(), positions_, s_.out_channels);
    yb = out.middleCols(b * positions_, positions_).transpose();
  }
  return const_view(y);
}

template <typename T>
CMap<T> Conv2d<T>::backward(const CRef<T>& dy, bool need_dx) {
  assert(dy.rows() == out_dim() && dy.cols() == batch_);
  MatMap<T> dyp = dyp_.shape(s_.out_channels, batch_ * positions_);
  for (Eigen::Index b = 0; b < batch_; ++b) {
    Eigen::Map<const Mat<T>> dyb(dy.col(b).data(), positions_, s_.out_channels);
    dyp.middleCols(b * positions_, positions_) = dyb.transpose();
  }
  MatMap<T> cols = cols_.view(patch_, batch_ * positions_);
  dw_.noalias() += dyp * cols.transpose();
  db_.noalias() += dyp.rowwise().sum();
  if (!need_dx) return CMap<T>(nullptr, 0, 0);
  MatMap<T> dcols = dcols_.shape(patch_, batch_ * positions_);
  dcols.noalias() = w_.transpose() * dyp;
  MatMap<T> dx = dx_.shape(in_dim(), batch_);
  col2im(dx);
  return const_view(dx);
}

template <typename T>
void Conv2d<T>::params(const std::string& prefix, std::vector<ParamView<T>>& out) {
  out.push_back({prefix + "weight",
                 {s_.out_channels, s_.in_channels, s_.kernel, s_.kernel},
                 w_.data(),
                 dw_.data(),
                 w_.size()});
  out.push_back({prefix + "bias", {s_.out_channels}, b_.data(), db_.data(), b_.size()});
}

template <typename T>
void Conv2d<T>::init(std::mt19937_64& rng) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(patch_));
  fill_uniform(w_.data(), w_.size(), bound, rng);
  fill_uniform(b_.data(), b_.size(), bound, rng);
}

template <typename T>
std::string Conv2d<T>::describe() const {
  auto n = [](int v) { return std::to_string(v); };
  return "Conv2d(in=" + n(s_.in_channels) + "x" + n(s_.height) + "x" + n(s_.width) +
         ",out=" + n(s_.out_channels) + ",k=" + n(s_.kernel) + ",s=" + n(s_.stride) +
         ",p=" + n(s_.pad) + ")";
}

template class Conv2d<float>;
template class Conv2d<double>;

}  // namespace flatslide::nn
