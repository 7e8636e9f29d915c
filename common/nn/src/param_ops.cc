// Gradient clipping, target-network update and the MSE loss.
#include <cmath>
#include <stdexcept>
#include <string>

#include "flatslide/nn/optim.h"

namespace flatslide::nn {

template <typename T>
double grad_norm(const std::vector<ParamView<T>>& params) {
  double sum = 0;
  for (const ParamView<T>& p : params) {
    Eigen::Map<const Vec<T>> g(p.grad, p.size);
    sum += g.template cast<double>().squaredNorm();
  }
  return std::sqrt(sum);
}

template <typename T>
double clip_grad_norm(const std::vector<ParamView<T>>& params, double max_norm) {
  if (!(max_norm > 0)) throw std::invalid_argument("clip_grad_norm: max_norm must be > 0");
  const double norm = grad_norm(params);
  if (!std::isfinite(norm) || norm <= max_norm) return norm;
  const T scale = static_cast<T>(max_norm / (norm + 1e-6));
  for (const ParamView<T>& p : params) Eigen::Map<Vec<T>>(p.grad, p.size) *= scale;
  return norm;
}

template <typename T>
void soft_update(Sequential<T>& target, const Sequential<T>& source, double tau) {
  if (!(tau >= 0 && tau <= 1)) {
    throw std::invalid_argument("soft_update: tau = " + std::to_string(tau) + " outside [0, 1]");
  }
  if (target.describe() != source.describe()) {
    throw std::invalid_argument("soft_update: architectures differ: target \"" + target.describe() +
                                "\", source \"" + source.describe() + "\"");
  }
  const auto& tp = target.params();
  const auto& sp = source.params();
  const T a = static_cast<T>(tau), b = static_cast<T>(1.0 - tau);
  for (size_t i = 0; i < tp.size(); ++i) {
    Eigen::Map<Vec<T>> t(tp[i].data, tp[i].size);
    Eigen::Map<const Vec<T>> s(sp[i].data, sp[i].size);
    t = a * s + b * t;
  }
}

template <typename T>
T mse_loss(const CRef<T>& pred, const CRef<T>& target, Mat<T>& grad) {
  if (pred.rows() != target.rows() || pred.cols() != target.cols()) {
    throw std::invalid_argument("mse_loss: prediction and target shapes differ");
  }
  grad.resize(pred.rows(), pred.cols());
  grad = pred - target;
  const T n = static_cast<T>(pred.size());
  const T loss = grad.squaredNorm() / n;
  grad *= T(2) / n;
  return loss;
}

template double grad_norm<float>(const std::vector<ParamView<float>>&);
template double grad_norm<double>(const std::vector<ParamView<double>>&);
template double clip_grad_norm<float>(const std::vector<ParamView<float>>&, double);
template double clip_grad_norm<double>(const std::vector<ParamView<double>>&, double);
template void soft_update<float>(Sequential<float>&, const Sequential<float>&, double);
template void soft_update<double>(Sequential<double>&, const Sequential<double>&, double);
template float mse_loss<float>(const CRef<float>&, const CRef<float>&, Mat<float>&);
template double mse_loss<double>(const CRef<double>&, const CRef<double>&, Mat<double>&);

}  // namespace flatslide::nn
