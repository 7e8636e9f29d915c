#include <cmath>
#include <stdexcept>
#include <string>

#include "flatslide/nn/optim.h"

namespace flatslide::nn {
namespace {

void check_config(const AdamConfig& c) {
  auto bad = [](const char* what, double v) {
    throw std::invalid_argument(std::string("AdamConfig: ") + what + " = " + std::to_string(v) +
                                " out of range");
  };
  if (!(c.lr > 0)) bad("lr", c.lr);
  if (!(c.beta1 >= 0 && c.beta1 < 1)) bad("beta1", c.beta1);
  if (!(c.beta2 >= 0 && c.beta2 < 1)) bad("beta2", c.beta2);
  if (!(c.eps > 0)) bad("eps", c.eps);
  if (!(c.weight_decay >= 0)) bad("weight_decay", c.weight_decay);
}

}  // namespace

template <typename T>
Adam<T>::Adam(std::vector<ParamView<T>> params, const AdamConfig& config)
    : params_(std::move(params)), config_(config) {
  check_config(config_);
  for (const ParamView<T>& p : params_) {
    m_.push_back(Vec<T>::Zero(p.size));
    v_.push_back(Vec<T>::Zero(p.size));
  }
}

template <typename T>
void Adam<T>::set_lr(double lr) {
  AdamConfig c = config_;
  c.lr = lr;
  check_config(c);
  config_ = c;
}

template <typename T>
void Adam<T>::step() {
  ++t_;
  const double bc1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const T step_size = static_cast<T>(config_.lr / bc1);
  const T inv_sqrt_bc2 = static_cast<T>(1.0 / std::sqrt(bc2));
  const T b1 = static_cast<T>(config_.beta1), b2 = static_cast<T>(config_.beta2);
  const T eps = static_cast<T>(config_.eps);
  const T decay = static_cast<T>(1.0 - config_.lr * config_.weight_decay);
  for (size_t i = 0; i < params_.size(); ++i) {
    const ParamView<T>& p = params_[i];
    Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> w(p.data, p.size);
    Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> g(p.grad, p.size);
    auto m = m_[i].array();
    auto v = v_[i].array();
    m = b1 * m + (T(1) - b1) * g;
    v = b2 * v + (T(1) - b2) * g.square();
    if (config_.weight_decay > 0) w *= decay;
    w -= step_size * m / (v.sqrt() * inv_sqrt_bc2 + eps);
  }
}

template <typename T>
void Adam<T>::set_state(int64_t steps, const std::vector<Vec<T>>& first,
                        const std::vector<Vec<T>>& second) {
  if (steps < 0) throw std::invalid_argument("Adam::set_state: negative step count");
  if (first.size() != params_.size() || second.size() != params_.size()) {
    throw std::invalid_argument("Adam::set_state: " + std::to_string(first.size()) + "/" +
                                std::to_string(second.size()) + " moments for " +
                                std::to_string(params_.size()) + " tensors");
  }
  for (size_t i = 0; i < params_.size(); ++i) {
    if (first[i].size() != params_[i].size || second[i].size() != params_[i].size) {
      throw std::invalid_argument("Adam::set_state: moment size mismatch for " + params_[i].name);
    }
  }
  m_ = first;
  v_ = second;
  t_ = steps;
}

template class Adam<float>;
template class Adam<double>;

}  // namespace flatslide::nn
