#include <cassert>
#include <string>

#include "flatslide/nn/layers.h"

namespace flatslide::nn {

template <typename T>
CMap<T> ReLU<T>::forward(const CRef<T>& x) {
  assert(x.rows() == dim_);
  batch_ = x.cols();
  MatMap<T> y = y_.shape(dim_, batch_);
  y = x.cwiseMax(T(0));
  return const_view(y);
}

template <typename T>
CMap<T> ReLU<T>::backward(const CRef<T>& dy, bool need_dx) {
  assert(dy.rows() == dim_ && dy.cols() == batch_);
  if (!need_dx) return CMap<T>(nullptr, 0, 0);
  MatMap<T> y = y_.view(dim_, batch_);
  MatMap<T> dx = dx_.shape(dim_, batch_);
  dx = (y.array() > T(0)).select(dy, T(0));
  return const_view(dx);
}

template <typename T>
std::string ReLU<T>::describe() const {
  return "ReLU(" + std::to_string(dim_) + ")";
}

template <typename T>
CMap<T> Tanh<T>::forward(const CRef<T>& x) {
  assert(x.rows() == dim_);
  batch_ = x.cols();
  MatMap<T> y = y_.shape(dim_, batch_);
  y = x.array().tanh();
  return const_view(y);
}

template <typename T>
CMap<T> Tanh<T>::backward(const CRef<T>& dy, bool need_dx) {
  assert(dy.rows() == dim_ && dy.cols() == batch_);
  if (!need_dx) return CMap<T>(nullptr, 0, 0);
  MatMap<T> y = y_.view(dim_, batch_);
  MatMap<T> dx = dx_.shape(dim_, batch_);
  dx = dy.array() * (T(1) - y.array().square());
  return const_view(dx);
}

template <typename T>
std::string Tanh<T>::describe() const {
  return "Tanh(" + std::to_string(dim_) + ")";
}

template class ReLU<float>;
template class ReLU<double>;
template class Tanh<float>;
template class Tanh<double>;

}  // namespace flatslide::nn
