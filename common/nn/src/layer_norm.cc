#include <cassert>
#include <stdexcept>
#include <string>

#include "flatslide/nn/layers.h"

namespace flatslide::nn {

template <typename T>
LayerNorm<T>::LayerNorm(int dim, double eps) : dim_(dim), eps_(static_cast<T>(eps)) {
  if (dim <= 0) throw std::invalid_argument("LayerNorm: dim must be positive");
  gamma_ = Vec<T>::Ones(dim);
  beta_ = Vec<T>::Zero(dim);
  dgamma_ = Vec<T>::Zero(dim);
  dbeta_ = Vec<T>::Zero(dim);
}

// Per column: xhat = (x - mean) * inv_std, y = gamma * xhat + beta.
template <typename T>
CMap<T> LayerNorm<T>::forward(const CRef<T>& x) {
  assert(x.rows() == dim_);
  batch_ = x.cols();
  MatMap<T> xhat = xhat_.shape(dim_, batch_);
  MatMap<T> y = y_.shape(dim_, batch_);
  MatMap<T> inv_std = inv_std_.shape(1, batch_);
  const T n = static_cast<T>(dim_);
  for (Eigen::Index j = 0; j < batch_; ++j) {
    const T mean = x.col(j).sum() / n;
    xhat.col(j) = x.col(j).array() - mean;
    const T var = xhat.col(j).squaredNorm() / n;
    inv_std(0, j) = T(1) / std::sqrt(var + eps_);
    xhat.col(j) *= inv_std(0, j);
  }
  y = (xhat.array().colwise() * gamma_.array()).colwise() + beta_.array();
  return const_view(y);
}

// dx = inv_std / n * (n * dxhat - sum(dxhat) - xhat * sum(dxhat * xhat)),
// with dxhat = dy * gamma, sums over the features of one column.
template <typename T>
CMap<T> LayerNorm<T>::backward(const CRef<T>& dy, bool need_dx) {
  assert(dy.rows() == dim_ && dy.cols() == batch_);
  MatMap<T> xhat = xhat_.view(dim_, batch_);
  dgamma_.array() += (dy.array() * xhat.array()).rowwise().sum();
  dbeta_.noalias() += dy.rowwise().sum();
  if (!need_dx) return CMap<T>(nullptr, 0, 0);
  MatMap<T> inv_std = inv_std_.view(1, batch_);
  MatMap<T> dxhat = dxhat_.shape(dim_, batch_);
  MatMap<T> dx = dx_.shape(dim_, batch_);
  dxhat = dy.array().colwise() * gamma_.array();
  const T n = static_cast<T>(dim_);
  for (Eigen::Index j = 0; j < batch_; ++j) {
    const T sum_d = dxhat.col(j).sum();
    const T sum_dx = dxhat.col(j).dot(xhat.col(j));
    dx.col(j) =
        (inv_std(0, j) / n) * (n * dxhat.col(j).array() - sum_d - xhat.col(j).array() * sum_dx);
  }
  return const_view(dx);
}

template <typename T>
void LayerNorm<T>::params(const std::string& prefix, std::vector<ParamView<T>>& out) {
  out.push_back({prefix + "weight", {dim_}, gamma_.data(), dgamma_.data(), gamma_.size()});
  out.push_back({prefix + "bias", {dim_}, beta_.data(), dbeta_.data(), beta_.size()});
}

template <typename T>
void LayerNorm<T>::init(std::mt19937_64& rng) {
  (void)rng;  // draws nothing: the sequence for later layers is unaffected
  gamma_.setOnes();
  beta_.setZero();
}

template <typename T>
std::string LayerNorm<T>::describe() const {
  return "LayerNorm(" + std::to_string(dim_) + ")";
}

template class LayerNorm<float>;
template class LayerNorm<double>;

}  // namespace flatslide::nn
