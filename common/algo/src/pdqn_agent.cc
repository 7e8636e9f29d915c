// P-DQN and MP-DQN (pdqn_agent.h).
#include "flatslide/pdqn_agent.h"

#include <cmath>
#include <limits>

#include "flatslide/random.h"
#include "td3_math.h"

namespace flatslide {

namespace {
constexpr int kView = 3;  // (a_d, cos theta, sin theta) per slot
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The presence flags (1 / 0) of every slot of a flat state column.
nn::Mat<float> presence(const FlatStateBuilder& f, const nn::CRef<float>& s) {
  nn::Mat<float> p(f.max_objects(), s.cols());
  for (Eigen::Index b = 0; b < s.cols(); ++b) {
    for (int j = 0; j < f.max_objects(); ++j) p(j, b) = s((j + 1) * f.slot_dim() - 1, b);
  }
  return p;
}

nn::Mat<float> squash(const nn::CRef<float>& u) { return u.array().tanh().matrix(); }
}  // namespace

struct PdqnAgent::Passes {
  nn::Mat<float> in;       // (dim + 3K) x P: [flat s; p_1 ... p_K]
  std::vector<int> state;  // P: the state of each pass
  std::vector<int> slot;   // P: MP-DQN, the slot whose Q it gives; P-DQN -1 (all)
};

PdqnAgent::PdqnAgent(const AgentConfig& c, const ObservationConfig& observation,
                     const WorkspaceConfig& workspace, const TaskConfig& task,
                     const PrimitiveConfig& bounds, bool multipass)
    : config_(c), bounds_(bounds), multipass_(multipass), obs_(observation, workspace, task),
      flat_(obs_, c.baseline.max_objects), k_(c.baseline.max_objects) {
  const PerObjectTd3Config& o = c.td3;
  const BaselineConfig& bl = c.baseline;
  const bool ln = o.actor.layer_norm;
  const int q_in = flat_.dim() + kView * k_;
  actor_ = std::make_unique<td3::Net>(flat_.dim(), bl.actor_hidden, 2 * k_, ln, o.actor_lr);
  actor_target_ = std::make_unique<td3::Net>(flat_.dim(), bl.actor_hidden, 2 * k_, ln, 0.0);
  q_ = std::make_unique<td3::Net>(q_in, bl.critic_hidden, k_, ln, o.critic_lr);
  q_target_ = std::make_unique<td3::Net>(q_in, bl.critic_hidden, k_, ln, 0.0);
  actor_->net.init(o.seed);
  q_->net.init(o.seed + 1);
  nn::soft_update(actor_target_->net, actor_->net, 1.0);
  nn::soft_update(q_target_->net, q_->net, 1.0);
  state_.resize(flat_.dim());
  slidable_.resize(k_);
}

PdqnAgent::~PdqnAgent() = default;

void PdqnAgent::build_passes(const nn::CRef<float>& s, const nn::CRef<float>& a,
                             const nn::CRef<float>& present, const std::vector<int>* only_slot,
                             Passes& p) const {
  const int dim = flat_.dim();
  p.state.clear();
  p.slot.clear();
  for (Eigen::Index b = 0; b < s.cols(); ++b) {
    if (!multipass_) {
      p.state.push_back(int(b));
      p.slot.push_back(-1);
      continue;
    }
    for (int j = 0; j < k_; ++j) {
      const bool wanted = only_slot ? (*only_slot)[b] == j : present(j, b) > 0;
      if (!wanted) continue;
      p.state.push_back(int(b));
      p.slot.push_back(j);
    }
  }
  p.in.setZero(dim + kView * k_, static_cast<Eigen::Index>(p.state.size()));
  for (size_t i = 0; i < p.state.size(); ++i) {
    const int b = p.state[i];
    p.in.col(i).head(dim) = s.col(b);
    for (int j = 0; j < k_; ++j) {
      const bool on = p.slot[i] < 0 ? present(j, b) > 0 : p.slot[i] == j;
      if (on) td3::critic_view(a(2 * j, b), a(2 * j + 1, b), &p.in(dim + kView * j, i));
    }
  }
}

nn::Mat<float> PdqnAgent::q_of(td3::Net& q, const Passes& p, int states) {
  const auto out = q.net.forward(p.in);
  if (!multipass_) return out;
  nn::Mat<float> values = nn::Mat<float>::Constant(k_, states, kNaN);
  for (size_t i = 0; i < p.state.size(); ++i) values(p.slot[i], p.state[i]) = out(p.slot[i], i);
  return values;
}

nn::Mat<float> PdqnAgent::q_values(const float* flat_state, nn::Mat<float>* actions) {
  const Eigen::Map<const nn::Mat<float>> s(flat_state, flat_.dim(), 1);
  const nn::Mat<float> a = squash(actor_->net.forward(s));
  if (actions) *actions = a.reshaped(2, k_);
  Passes p;
  build_passes(s, a, presence(flat_, s), nullptr, p);
  return q_of(*q_, p, 1);
}

AgentAction PdqnAgent::act(const SlideEnv& env, const Exploration& explore,
                           std::mt19937_64& rng) {
  flat_.build(env.scene(), env.states(), state_.data(), slidable_.data());
  nn::Mat<float> a;
  const nn::Mat<float> q = q_values(state_.data(), &a);
  std::vector<int> slidable;
  int best = -1;
  for (int j = 0; j < k_; ++j) {
    if (slidable_[j] <= 0) continue;  // padded or not slidable
    slidable.push_back(j);
    if (best < 0 || q(j, 0) > q(best, 0)) best = j;
  }
  AgentAction out;
  if (best < 0) return out;  // object 0, d 0: rejected, a wasted step
  if (explore.epsilon > 0 && uniform01(rng) < explore.epsilon) {
    best = slidable[uniform_index(rng, slidable.size())];
  }
  float a_d = a(0, best), a_theta = a(1, best);
  if (explore.delta > 0) {
    a_d = std::clamp(a_d + float(explore.delta * standard_normal(rng)), -1.0f, 1.0f);
    a_theta = td3::wrap_unit(a_theta + float(explore.delta * standard_normal(rng)));
  }
  out.slide = {best, td3::from_unit_distance(bounds_, a_d), std::numbers::pi * a_theta};
  return out;
}

void PdqnAgent::targets(const FlatBatch& b, std::vector<float>& y) {
  const nn::Mat<float> a = squash(actor_target_->net.forward(b.s_next));
  Passes p;
  build_passes(b.s_next, a, presence(flat_, b.s_next), nullptr, p);
  const nn::Mat<float> q = q_of(*q_target_, p, b.size());
  y.resize(b.size());
  for (int i = 0; i < b.size(); ++i) {
    float best = -std::numeric_limits<float>::infinity();
    for (int j = 0; j < k_; ++j) {
      if (b.slidable_next(j, i) > 0) best = std::max(best, q(j, i));
    }
    const bool bootstrap = std::isfinite(best) && b.discount[i] > 0;
    y[i] = b.reward[i] + (bootstrap ? b.discount[i] * best : 0.0f);
  }
}

double PdqnAgent::critic_step(const FlatBatch& b, const std::vector<float>& y,
                              UpdateStats& stats) {
  // Every slot's parameters from the current actor, the executed slot's
  // replaced by the executed action.
  nn::Mat<float> a = squash(actor_->net.forward(b.s));
  for (int i = 0; i < b.size(); ++i) {
    const int k = b.executed[i];
    a(2 * k, i) = td3::to_unit_distance(bounds_, b.primitive[i].distance);
    a(2 * k + 1, i) = td3::wrap_unit(float(b.primitive[i].angle / std::numbers::pi));
  }
  Passes p;
  build_passes(b.s, a, b.present, &b.executed, p);
  q_->net.zero_grad();
  const auto out = q_->net.forward(p.in);
  nn::Mat<float> dy = nn::Mat<float>::Zero(out.rows(), out.cols());
  double loss = 0, q_sum = 0;
  const float n = float(b.size());
  for (int i = 0; i < b.size(); ++i) {  // pass i is state i in both variants
    const float q = out(b.executed[i], i), e = q - y[i];
    loss += double(e) * e / n;
    q_sum += q;
    dy(b.executed[i], i) = 2 * e / n;
  }
  stats.q_mean = q_sum / n;
  q_->net.backward(dy, /*need_dx=*/false);
  stats.critic_grad_norm = q_->step(config_.td3.grad_clip, stats.skipped_steps);
  return loss;
}

double PdqnAgent::actor_step(const FlatBatch& b, int& skipped) {
  const int dim = flat_.dim();
  actor_->net.zero_grad();
  const nn::Mat<float> u = actor_->net.forward(b.s);
  const nn::Mat<float> a = squash(u);
  Passes p;
  build_passes(b.s, a, b.present, nullptr, p);
  q_->net.zero_grad();
  const auto out = q_->net.forward(p.in);
  nn::Mat<float> dy = nn::Mat<float>::Zero(out.rows(), out.cols());
  const float w = -1.0f / float(b.size());
  double loss = 0;
  for (size_t i = 0; i < p.state.size(); ++i) {
    for (int j = 0; j < k_; ++j) {
      const bool mine = p.slot[i] < 0 || p.slot[i] == j;
      if (!mine || b.slidable(j, p.state[i]) <= 0) continue;
      dy(j, i) = w;
      loss += w * out(j, i);
    }
  }
  const nn::Mat<float> d_in = q_->net.backward(dy, /*need_dx=*/true);
  const float count = std::max(1.0f, b.present.sum());
  const float reg = float(config_.td3.preact_penalty);
  nn::Mat<float> du = nn::Mat<float>::Zero(2 * k_, b.size());
  for (size_t i = 0; i < p.state.size(); ++i) {
    const int s = p.state[i];
    for (int j = 0; j < k_; ++j) {
      const bool on = p.slot[i] < 0 ? b.present(j, s) > 0 : p.slot[i] == j;
      if (!on) continue;
      float gd = 0, gt = 0;
      td3::chain_to_preact(&d_in(dim + kView * j, i), a(2 * j, s), a(2 * j + 1, s), 0, 0, gd, gt);
      du(2 * j, s) += gd;
      du(2 * j + 1, s) += gt;
    }
  }
  for (int s = 0; s < b.size(); ++s) {  // the pre-activation penalty, real slots
    for (int j = 0; j < k_; ++j) {
      if (b.present(j, s) <= 0) continue;
      for (int r = 2 * j; r < 2 * j + 2; ++r) {
        loss += reg * u(r, s) * u(r, s) / count;
        du(r, s) += 2 * reg * u(r, s) / count;
      }
    }
  }
  actor_->net.backward(du, /*need_dx=*/false);
  q_->net.zero_grad();  // the actor loss must not move the Q-network
  actor_->step(config_.td3.grad_clip, skipped);
  return loss;
}

UpdateStats PdqnAgent::update(const std::vector<Transition>& transitions, std::mt19937_64&) {
  build_flat_batch(flat_, transitions, batch_);
  for (int k : batch_.executed) {
    if (k < 0) throw std::invalid_argument("P-DQN: a transition without an executed object");
  }
  UpdateStats stats;
  std::vector<float> y;
  targets(batch_, y);
  double sum = 0;
  for (float v : y) sum += v;
  stats.target_mean = y.empty() ? 0 : sum / y.size();
  stats.critic_loss = critic_step(batch_, y, stats);
  stats.actor_loss = actor_step(batch_, stats.skipped_steps);
  stats.actor_updated = true;
  nn::soft_update(actor_target_->net, actor_->net, config_.td3.tau);
  nn::soft_update(q_target_->net, q_->net, config_.td3.tau);
  ++updates_;
  return stats;
}

void PdqnAgent::save(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  actor_->save(dir, "actor");
  actor_target_->save(dir, "actor_target");
  q_->save(dir, "q");
  q_target_->save(dir, "q_target");
  td3::write_agent_file(dir, std::string(algorithm_name(algorithm())), updates_);
}

void PdqnAgent::load(const std::filesystem::path& dir) {
  const int64_t updates = td3::read_agent_file(dir, std::string(algorithm_name(algorithm())));
  actor_->load(dir, "actor");
  actor_target_->load(dir, "actor_target");
  q_->load(dir, "q");
  q_target_->load(dir, "q_target");
  updates_ = updates;
}

std::vector<ActingNetwork> PdqnAgent::acting_networks() {
  return {{"actor", &actor_->net}, {"q", &q_->net}};
}

}  // namespace flatslide
