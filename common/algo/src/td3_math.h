// Small pieces shared by the baselines (internal to common/algo): action
// units, the critic's view of an action, the chain rule back through it, and
// a plain MLP with its Adam and checkpoint files.
//
// Action units (as PerObjectTd3Agent): a_d, a_theta in [-1, 1];
//   d = d_min + (a_d + 1) / 2 (d_max - d_min)  (m),  theta = pi a_theta (rad).
// Critics see (a_d, cos theta, sin theta), continuous across theta = +-pi.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"
#include "flatslide/nn/serialize.h"
#include "flatslide/sim_config.h"

namespace flatslide::td3 {

inline constexpr float kPi = std::numbers::pi_v<float>;

// An angle in action units (theta / pi) wrapped into [-1, 1).
inline float wrap_unit(float a) { return a - 2.0f * std::floor((a + 1.0f) / 2.0f); }

// {0, +-o for o in offsets}, in action units (the search and refinement grids).
inline std::vector<float> with_signs(const std::vector<double>& offsets) {
  std::vector<float> out{0.f};
  for (double o : offsets) {
    out.push_back(float(o));
    out.push_back(float(-o));
  }
  return out;
}

inline float to_unit_distance(const PrimitiveConfig& b, double d) {
  const double span = b.d_max - b.d_min;
  return span > 0 ? float(std::clamp(2 * (d - b.d_min) / span - 1, -1.0, 1.0)) : 0.f;
}
inline double from_unit_distance(const PrimitiveConfig& b, float a_d) {
  return b.d_min + 0.5 * (a_d + 1.0) * (b.d_max - b.d_min);
}

// Writes (a_d, cos pi a_theta, sin pi a_theta) at out[0..2].
inline void critic_view(float a_d, float a_theta, float* out) {
  out[0] = a_d;
  out[1] = std::cos(kPi * a_theta);
  out[2] = std::sin(kPi * a_theta);
}

// dL/du_d and dL/du_theta from dL/d(critic view) `g` (3 floats), the squashed
// action a = tanh(u) and the pre-activation penalty's gradient `reg_d`,
// `reg_theta` (already scaled).
inline void chain_to_preact(const float* g, float a_d, float a_theta, float reg_d,
                            float reg_theta, float& du_d, float& du_theta) {
  const float th = kPi * a_theta;
  const float d_theta = kPi * (-std::sin(th) * g[1] + std::cos(th) * g[2]);
  du_d = g[0] * (1 - a_d * a_d) + reg_d;
  du_theta = d_theta * (1 - a_theta * a_theta) + reg_theta;
}

// An MLP with its optimizer (none for a target network).
struct Net {
  nn::Sequential<float> net;
  std::unique_ptr<nn::Adam<float>> opt;

  Net(int in, const std::vector<int>& hidden, int out, bool layer_norm, double lr) {
    nn::MlpSpec s;
    s.in = in;
    s.hidden = hidden;
    s.out = out;
    s.layer_norm = layer_norm;
    net = nn::make_mlp<float>(s);
    if (lr > 0) opt = std::make_unique<nn::Adam<float>>(net.params(), nn::AdamConfig{lr});
  }
  // Clips the gradient norm and steps (a non-finite gradient skips the step
  // and counts it in `skipped`); returns the norm before clipping.
  double step(double clip, int& skipped) {
    const double norm = nn::clip_grad_norm(net.params(), clip);
    if (!std::isfinite(norm)) ++skipped;
    else if (opt) opt->step();
    return norm;
  }
  void save(const std::filesystem::path& dir, const std::string& name) const {
    nn::save_weights(dir / (name + ".bin"), net, opt.get());
  }
  void load(const std::filesystem::path& dir, const std::string& name) {
    nn::load_weights(dir / (name + ".bin"), net, opt.get());
  }
};

}  // namespace flatslide::td3

#include <fstream>
#include <stdexcept>

namespace flatslide::td3 {

// <dir>/agent.txt: "algorithm NAME" and "updates N" lines.
inline void write_agent_file(const std::filesystem::path& dir, const std::string& algorithm,
                             int64_t updates) {
  std::ofstream(dir / "agent.txt") << "algorithm " << algorithm << "\nupdates " << updates
                                   << "\n";
}
// Throws std::runtime_error naming the file unless it is `algorithm`'s.
inline int64_t read_agent_file(const std::filesystem::path& dir, const std::string& algorithm) {
  std::ifstream in(dir / "agent.txt");
  std::string k1, name, k2;
  int64_t updates = -1;
  if (!(in >> k1 >> name >> k2 >> updates) || k1 != "algorithm" || k2 != "updates" ||
      updates < 0) {
    throw std::runtime_error((dir / "agent.txt").string() +
                             ": expected 'algorithm NAME' and 'updates N'");
  }
  if (name != algorithm) {
    throw std::runtime_error((dir / "agent.txt").string() + ": a checkpoint of " + name +
                             ", not of " + algorithm);
  }
  return updates;
}

}  // namespace flatslide::td3
