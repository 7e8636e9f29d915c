#include "flatslide/nn/sequential.h"

#include <algorithm>
#include <new>
#include <random>
#include <stdexcept>

#include "flatslide/nn/layers.h"

namespace flatslide::nn {

template <typename T>
void Sequential<T>::add(std::unique_ptr<Layer<T>> layer) {
  if (!layers_.empty() && layer->in_dim() != layers_.back()->out_dim()) {
    throw std::invalid_argument("Sequential: " + layer->describe() + " takes " +
                                std::to_string(layer->in_dim()) + " inputs but " +
                                layers_.back()->describe() + " gives " +
                                std::to_string(layers_.back()->out_dim()));
  }
  layer->params(std::to_string(layers_.size()) + ".", params_);
  layers_.push_back(std::move(layer));
}

template <typename T>
CMap<T> Sequential<T>::forward(const CRef<T>& x) {
  if (layers_.empty()) throw std::invalid_argument("Sequential::forward: no layers");
  if (x.rows() != in_dim()) {
    throw std::invalid_argument("Sequential::forward: input has " + std::to_string(x.rows()) +
                                " rows, network takes " + std::to_string(in_dim()));
  }
  batch_ = x.cols();
  CMap<T> y = layers_.front()->forward(x);
  for (size_t i = 1; i < layers_.size(); ++i) {
    // A CMap binds to CRef without a copy.
    new (&y) CMap<T>(layers_[i]->forward(y));
  }
  return y;
}

template <typename T>
CMap<T> Sequential<T>::backward(const CRef<T>& dy, bool need_dx) {
  if (layers_.empty() || dy.rows() != out_dim() || dy.cols() != batch_) {
    throw std::invalid_argument("Sequential::backward: gradient is " + std::to_string(dy.rows()) +
                                " x " + std::to_string(dy.cols()) + ", expected " +
                                std::to_string(out_dim()) + " x " + std::to_string(batch_) +
                                " from the last forward");
  }
  const size_t n = layers_.size();
  CMap<T> g = layers_[n - 1]->backward(dy, need_dx || n > 1);
  for (size_t i = n - 1; i-- > 0;) {
    new (&g) CMap<T>(layers_[i]->backward(g, need_dx || i > 0));
  }
  return g;
}

template <typename T>
void Sequential<T>::zero_grad() {
  for (const ParamView<T>& p : params_) std::fill(p.grad, p.grad + p.size, T(0));
}

template <typename T>
void Sequential<T>::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (auto& layer : layers_) layer->init(rng);
}

template <typename T>
std::string Sequential<T>::describe() const {
  std::string s;
  for (const auto& layer : layers_) {
    if (!s.empty()) s += ';';
    s += layer->describe();
  }
  return s;
}

template <typename T>
int64_t Sequential<T>::num_params() const {
  int64_t n = 0;
  for (const ParamView<T>& p : params_) n += p.size;
  return n;
}

template <typename T>
int Sequential<T>::in_dim() const {
  return layers_.empty() ? 0 : layers_.front()->in_dim();
}

template <typename T>
int Sequential<T>::out_dim() const {
  return layers_.empty() ? 0 : layers_.back()->out_dim();
}

template <typename T>
Sequential<T> make_mlp(const MlpSpec& spec) {
  Sequential<T> net;
  int width = spec.in;
  for (int h : spec.hidden) {
    net.template emplace<Linear<T>>(width, h);
    if (spec.layer_norm) net.template emplace<LayerNorm<T>>(h);
    if (spec.activation == Activation::kReLU) {
      net.template emplace<ReLU<T>>(h);
    } else {
      net.template emplace<Tanh<T>>(h);
    }
    width = h;
  }
  net.template emplace<Linear<T>>(width, spec.out);
  if (spec.tanh_output) net.template emplace<Tanh<T>>(spec.out);
  return net;
}

template class Sequential<float>;
template class Sequential<double>;
template Sequential<float> make_mlp<float>(const MlpSpec&);
template Sequential<double> make_mlp<double>(const MlpSpec&);

}  // namespace flatslide::nn
