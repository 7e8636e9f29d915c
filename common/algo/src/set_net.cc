#include "flatslide/set_net.h"

#include <limits>
#include <stdexcept>

#include "flatslide/nn/layers.h"
#include "flatslide/nn/optim.h"
#include "flatslide/nn/serialize.h"

namespace flatslide {

namespace {
nn::Sequential<float> make_encoder(int in, const SetNetSpec& spec) {
  nn::MlpSpec s;
  s.in = in;
  s.hidden = std::vector<int>(spec.encoder.begin(), spec.encoder.end() - 1);
  s.out = spec.encoder.back();
  s.layer_norm = spec.layer_norm;
  nn::Sequential<float> net = nn::make_mlp<float>(s);
  net.emplace<nn::ReLU<float>>(spec.encoder.back());
  return net;
}

nn::Sequential<float> make_head(int in, int out, const SetNetSpec& spec) {
  nn::MlpSpec s;
  s.in = in;
  s.hidden = spec.head;
  s.out = out;
  s.tanh_output = spec.tanh_output;
  s.layer_norm = spec.layer_norm;
  return nn::make_mlp<float>(s);
}
}  // namespace

SetNet::SetNet(int object_dim, int extra_dim, int out_dim, const SetNetSpec& spec)
    : object_dim_(object_dim),
      extra_dim_(extra_dim),
      out_dim_(out_dim),
      width_(spec.encoder.empty() ? 0 : spec.encoder.back()),
      context_max_(spec.context_max),
      enc_(spec.encoder.empty() ? nn::Sequential<float>{} : make_encoder(object_dim, spec)),
      head_(make_head((spec.context_max ? 3 : 2) * width_ + extra_dim, out_dim, spec)) {
  if (spec.encoder.empty()) throw std::invalid_argument("SetNetSpec.encoder is empty");
}

nn::CMap<float> SetNet::forward(const nn::CRef<float>& x, const std::vector<int>& offsets,
                                const std::vector<int>& query, const nn::CRef<float>& extra) {
  const int n = static_cast<int>(x.cols());
  if (x.rows() != object_dim_ || offsets.size() < 2 || offsets.front() != 0 ||
      offsets.back() != n || extra.rows() != extra_dim_ ||
      (extra_dim_ > 0 && extra.cols() != static_cast<Eigen::Index>(query.size()))) {
    throw std::invalid_argument("SetNet::forward: inconsistent sizes");
  }
  offsets_ = offsets;
  query_ = query;
  state_of_.resize(n);
  const int states = static_cast<int>(offsets.size()) - 1;
  for (int s = 0; s < states; ++s) {
    for (int j = offsets[s]; j < offsets[s + 1]; ++j) state_of_[j] = s;
  }
  const auto e = enc_.forward(x);
  context_.resize(width_, states);
  for (int s = 0; s < states; ++s) {
    const int count = offsets[s + 1] - offsets[s];
    context_.col(s) = e.middleCols(offsets[s], count).rowwise().sum() / float(std::max(1, count));
  }
  head_in_.resize(width_ + context_rows() + extra_dim_, static_cast<Eigen::Index>(query.size()));
  for (size_t q = 0; q < query.size(); ++q) {
    const int j = query[q];
    head_in_.col(q).head(width_) = e.col(j);
    head_in_.col(q).segment(width_, width_) = context_.col(state_of_[j]);
    if (extra_dim_ > 0) head_in_.col(q).tail(extra_dim_) = extra.col(q);
  }
  if (context_max_) max_over_others(e);
  return head_.forward(head_in_);
}

// Rows 2w..3w of head_in_: per queried object k, the elementwise max of e
// over the other objects of its state (0 when k is alone). Column by
// column, so Eigen vectorises it; e is kept for the backward pass.
void SetNet::max_over_others(const nn::CRef<float>& e) {
  enc_out_ = e;
  for (size_t q = 0; q < query_.size(); ++q) {
    const int k = query_[q];
    const int s = state_of_[k];
    auto m = head_in_.col(q).segment(2 * width_, width_);
    m.setConstant(-std::numeric_limits<float>::infinity());
    for (int j = offsets_[s]; j < offsets_[s + 1]; ++j) {
      if (j != k) m = m.cwiseMax(e.col(j));
    }
    if (offsets_[s + 1] - offsets_[s] < 2) m.setZero();
  }
}

// d_max: w x queries, dL/d m_k. Each row's gradient goes to the first other
// object whose e equals the max in that row (ties are measure-zero except
// at 0, where the encoder's ReLU passes no gradient anyway).
void SetNet::max_backward(const nn::CRef<float>& d_max) {
  for (Eigen::Index q = 0; q < d_max.cols(); ++q) {
    const int k = query_[q];
    const int s = state_of_[k];
    const auto m = head_in_.col(q).segment(2 * width_, width_).array();
    open_.setOnes(width_);
    for (int j = offsets_[s]; j < offsets_[s + 1]; ++j) {
      if (j == k) continue;
      const auto hit = (enc_out_.col(j).array() == m).cast<float>() * open_.array();
      d_enc_.col(j).array() += hit * d_max.col(q).array();
      open_.array() -= hit;
    }
  }
}

nn::CMap<float> SetNet::backward(const nn::CRef<float>& dy) {
  const auto dh = head_.backward(dy, /*need_dx=*/true);
  const int n = static_cast<int>(state_of_.size());
  const int states = static_cast<int>(offsets_.size()) - 1;
  d_enc_.setZero(width_, n);
  Mat& d_context = d_context_;
  d_context.setZero(width_, states);
  for (size_t q = 0; q < query_.size(); ++q) {
    const int j = query_[q];
    d_enc_.col(j) += dh.col(q).head(width_);
    d_context.col(state_of_[j]) += dh.col(q).segment(width_, width_);
  }
  for (int s = 0; s < states; ++s) {
    const int count = offsets_[s + 1] - offsets_[s];
    if (count == 0) continue;
    d_enc_.middleCols(offsets_[s], count).colwise() += d_context.col(s) / float(count);
  }
  if (context_max_) max_backward(dh.middleRows(2 * width_, width_));
  enc_.backward(d_enc_, /*need_dx=*/false);
  auto d_extra = d_extra_.shape(extra_dim_, static_cast<Eigen::Index>(query_.size()));
  if (extra_dim_ > 0) d_extra = dh.bottomRows(extra_dim_);
  return nn::const_view(d_extra);
}

std::vector<nn::ParamView<float>> SetNet::params() const {
  std::vector<nn::ParamView<float>> out;
  for (auto p : enc_.params()) {
    p.name = "enc." + p.name;
    out.push_back(p);
  }
  for (auto p : head_.params()) {
    p.name = "head." + p.name;
    out.push_back(p);
  }
  return out;
}

void SetNet::zero_grad() {
  enc_.zero_grad();
  head_.zero_grad();
}

void SetNet::init(uint64_t seed) {
  enc_.init(seed);
  head_.init(seed ^ 0x9E3779B97F4A7C15ull);
}

std::string SetNet::describe() const {
  return "SetNet(enc=" + enc_.describe() + (context_max_ ? ";context=mean+max" : "") +
         ";head=" + head_.describe() + ")";
}

void SetNet::soft_update_from(const SetNet& source, double tau) {
  nn::soft_update(enc_, source.enc_, tau);
  nn::soft_update(head_, source.head_, tau);
}

void save_set_net(const std::filesystem::path& dir, const std::string& name, SetNet& net,
                  SetNetAdam* opt) {
  nn::save_weights(dir / (name + ".enc.bin"), net.encoder(), opt ? &opt->encoder() : nullptr);
  nn::save_weights(dir / (name + ".head.bin"), net.head(), opt ? &opt->head() : nullptr);
}

void load_set_net(const std::filesystem::path& dir, const std::string& name, SetNet& net,
                  SetNetAdam* opt) {
  nn::load_weights(dir / (name + ".enc.bin"), net.encoder(), opt ? &opt->encoder() : nullptr);
  nn::load_weights(dir / (name + ".head.bin"), net.head(), opt ? &opt->head() : nullptr);
}

}  // namespace flatslide
