#include <cassert>
#include <cmath>
#include <stdexcept>

#include "flatslide/nn/init.h"
#include "flatslide/nn/layers.h"

namespace flatslide::nn {

template <typename T>
Linear<T>::Linear(int in, int out) : in_(in), out_(out) {
  if (in <= 0 || out <= 0) throw std::invalid_argument("Linear: dimensions must be positive");
  w_ = RowMat<T>::Zero(out, in);
  dw_ = RowMat<T>::Zero(out, in);
  b_ = Vec<T>::Zero(out);
  db_ = Vec<T>::Zero(out);
}

template <typename T>
CMap<T> Linear<T>::forward(const CRef<T>& x) {
  assert(x.rows() == in_);
  x_ = x.data();
  x_stride_ = x.outerStride();
  batch_ = x.cols();
  MatMap<T> y = y_.shape(out_, batch_);
  y.noalias() = w_ * x;
  y.colwise() += b_;
  return const_view(y);
}

template <typename T>
CMap<T> Linear<T>::backward(const CRef<T>& dy, bool need_dx) {
  assert(dy.rows() == out_ && dy.cols() == batch_);
  Eigen::Map<const Mat<T>, 0, Eigen::OuterStride<>> x(x_, in_, batch_,
                                                      Eigen::OuterStride<>(x_stride_));
  dw_.noalias() += dy * x.transpose();
  db_.noalias() += dy.rowwise().sum();
  if (!need_dx) return CMap<T>(nullptr, 0, 0);
  MatMap<T> dx = dx_.shape(in_, batch_);
  dx.noalias() = w_.transpose() * dy;
  return const_view(dx);
}

template <typename T>
void Linear<T>::params(const std::string& prefix, std::vector<ParamView<T>>& out) {
  out.push_back({prefix + "weight", {out_, in_}, w_.data(), dw_.data(), w_.size()});
  out.push_back({prefix + "bias", {out_}, b_.data(), db_.data(), b_.size()});
}

template <typename T>
void Linear<T>::init(std::mt19937_64& rng) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(in_));
  fill_uniform(w_.data(), w_.size(), bound, rng);
  fill_uniform(b_.data(), b_.size(), bound, rng);
}

template <typename T>
std::string Linear<T>::describe() const {
  return "Linear(" + std::to_string(in_) + "," + std::to_string(out_) + ")";
}

template class Linear<float>;
template class Linear<double>;

}  // namespace flatslide::nn
