// NetworkWeights <-> Sequential/Adam, with every check a loader must make.
#include "flatslide/nn/weights_proto.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace flatslide::nn {
namespace {

using Views = std::vector<ParamView<float>>;

void check_opt_matches(const Sequential<float>& net, const Adam<float>& opt) {
  const Views& a = net.params();
  const Views& b = opt.params();
  bool same = a.size() == b.size();
  for (size_t i = 0; same && i < a.size(); ++i) same = a[i].data == b[i].data;
  if (!same) throw std::invalid_argument("weights: optimizer is not built on this network");
}

void fill_tensor(idl::Tensor& t, const std::string& name, const std::vector<int64_t>& shape,
                 const float* data, int64_t size) {
  t.set_name(name);
  for (int64_t d : shape) t.add_shape(d);
  t.mutable_data()->Add(data, data + size);
}

std::string shape_str(const std::vector<int64_t>& s) {
  std::string r = "[";
  for (size_t i = 0; i < s.size(); ++i) r += (i ? "," : "") + std::to_string(s[i]);
  return r + "]";
}

// Name, shape, size and finiteness of one stored tensor against the view.
void check_tensor(const idl::Tensor& t, const ParamView<float>& p, const std::string& where) {
  if (t.name() != p.name) {
    throw WeightsError("weights: " + where + " tensor '" + t.name() + "' found where '" + p.name +
                       "' was expected");
  }
  const std::vector<int64_t> shape(t.shape().begin(), t.shape().end());
  if (shape != p.shape) {
    throw WeightsError("weights: " + where + " tensor '" + p.name + "' has shape " +
                       shape_str(shape) + ", network needs " + shape_str(p.shape));
  }
  if (t.data_size() != p.size) {
    throw WeightsError("weights: " + where + " tensor '" + p.name + "' holds " +
                       std::to_string(t.data_size()) + " values, its shape needs " +
                       std::to_string(p.size));
  }
  for (int i = 0; i < t.data_size(); ++i) {
    if (!std::isfinite(t.data(i))) {
      throw WeightsError("weights: " + where + " tensor '" + p.name + "' value " +
                         std::to_string(i) + " is " + std::to_string(t.data(i)));
    }
  }
}

void check_tensors(const google::protobuf::RepeatedPtrField<idl::Tensor>& ts, const Views& ps,
                   const std::string& where) {
  if (ts.size() != static_cast<int>(ps.size())) {
    throw WeightsError("weights: " + std::to_string(ts.size()) + " " + where +
                       " tensors, network has " + std::to_string(ps.size()));
  }
  for (size_t i = 0; i < ps.size(); ++i) check_tensor(ts[static_cast<int>(i)], ps[i], where);
}

void check_optimizer(const idl::NetworkWeights& msg, const Views& ps) {
  if (!msg.has_optimizer()) throw WeightsError("weights: no optimizer state in the message");
  const idl::AdamState& s = msg.optimizer();
  if (s.step() < 0) throw WeightsError("weights: optimizer step " + std::to_string(s.step()));
  check_tensors(s.first_moment(), ps, "optimizer first-moment");
  check_tensors(s.second_moment(), ps, "optimizer second-moment");
  for (const idl::Tensor& t : s.second_moment()) {
    for (float v : t.data()) {
      if (v < 0) throw WeightsError("weights: negative second moment in '" + t.name() + "'");
    }
  }
}

void check_header(const idl::NetworkWeights& msg, const Sequential<float>& net) {
  if (msg.format_version() != kWeightsFormatVersion) {
    throw WeightsError("weights: format version " + std::to_string(msg.format_version()) +
                       " is not supported (this build reads version " +
                       std::to_string(kWeightsFormatVersion) + ")");
  }
  if (msg.architecture() != net.describe()) {
    throw WeightsError("weights: architecture mismatch: message has \"" + msg.architecture() +
                       "\", network is \"" + net.describe() + "\"");
  }
  const uint64_t sum = weights_checksum(msg);
  if (sum != msg.checksum()) {
    throw WeightsError("weights: checksum mismatch (stored " + std::to_string(msg.checksum()) +
                       ", computed " + std::to_string(sum) + "): data corrupted");
  }
}

std::vector<Vec<float>> to_vectors(const google::protobuf::RepeatedPtrField<idl::Tensor>& ts) {
  std::vector<Vec<float>> out;
  for (const idl::Tensor& t : ts)
    out.push_back(Eigen::Map<const Vec<float>>(t.data().data(), t.data_size()));
  return out;
}

// FNV-1a 64.
struct Fnv {
  uint64_t h = 14695981039346656037ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void u64(uint64_t v) {  // little-endian regardless of the host
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void f32(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    unsigned char b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<unsigned char>(u >> (8 * i));
    bytes(b, 4);
  }
  void str(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  void tensor(const idl::Tensor& t) {
    str(t.name());
    u64(static_cast<uint64_t>(t.shape_size()));
    for (int64_t d : t.shape()) u64(static_cast<uint64_t>(d));
    u64(static_cast<uint64_t>(t.data_size()));
    for (float f : t.data()) f32(f);
  }
};

}  // namespace

uint64_t weights_checksum(const idl::NetworkWeights& msg) {
  Fnv f;
  f.str(msg.architecture());
  f.u64(static_cast<uint64_t>(msg.tensors_size()));
  for (const idl::Tensor& t : msg.tensors()) f.tensor(t);
  f.u64(msg.has_optimizer() ? 1 : 0);
  if (msg.has_optimizer()) {
    const idl::AdamState& s = msg.optimizer();
    f.u64(static_cast<uint64_t>(s.step()));
    for (float v : {s.lr(), s.beta1(), s.beta2(), s.eps(), s.weight_decay()}) f.f32(v);
    f.u64(static_cast<uint64_t>(s.first_moment_size()));
    for (const idl::Tensor& t : s.first_moment()) f.tensor(t);
    f.u64(static_cast<uint64_t>(s.second_moment_size()));
    for (const idl::Tensor& t : s.second_moment()) f.tensor(t);
  }
  return f.h;
}

idl::NetworkWeights to_proto(const Sequential<float>& net, const Adam<float>* opt) {
  idl::NetworkWeights msg;
  msg.set_format_version(kWeightsFormatVersion);
  msg.set_architecture(net.describe());
  for (const ParamView<float>& p : net.params()) {
    fill_tensor(*msg.add_tensors(), p.name, p.shape, p.data, p.size);
  }
  if (opt) {
    check_opt_matches(net, *opt);
    idl::AdamState& s = *msg.mutable_optimizer();
    s.set_step(opt->steps());
    s.set_lr(static_cast<float>(opt->config().lr));
    s.set_beta1(static_cast<float>(opt->config().beta1));
    s.set_beta2(static_cast<float>(opt->config().beta2));
    s.set_eps(static_cast<float>(opt->config().eps));
    s.set_weight_decay(static_cast<float>(opt->config().weight_decay));
    const Views& ps = net.params();
    for (size_t i = 0; i < ps.size(); ++i) {
      fill_tensor(*s.add_first_moment(), ps[i].name, ps[i].shape, opt->first_moment(i).data(),
                  ps[i].size);
      fill_tensor(*s.add_second_moment(), ps[i].name, ps[i].shape, opt->second_moment(i).data(),
                  ps[i].size);
    }
  }
  msg.set_checksum(weights_checksum(msg));
  return msg;
}

void from_proto(const idl::NetworkWeights& msg, Sequential<float>& net, Adam<float>* opt) {
  if (opt) check_opt_matches(net, *opt);
  // Every check first: nothing is written unless all pass.
  check_header(msg, net);
  const Views& ps = net.params();
  check_tensors(msg.tensors(), ps, "network");
  if (opt) check_optimizer(msg, ps);
  for (size_t i = 0; i < ps.size(); ++i) {
    const auto& d = msg.tensors(static_cast<int>(i)).data();
    std::copy(d.begin(), d.end(), ps[i].data);
  }
  if (opt) {
    const idl::AdamState& s = msg.optimizer();
    opt->set_state(s.step(), to_vectors(s.first_moment()), to_vectors(s.second_moment()));
  }
}

}  // namespace flatslide::nn
