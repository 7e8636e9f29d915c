// ArbitraryTD3 (arbitrary_td3_agent.h).
#include "flatslide/arbitrary_td3_agent.h"

#include <cmath>

#include "flatslide/random.h"
#include "td3_math.h"

namespace flatslide {

namespace {
constexpr int kAction = 4;  // (a_cx, a_cy, a_d, a_theta)
constexpr int kView = 5;    // (a_cx, a_cy, a_d, cos theta, sin theta)

nn::Mat<float> squash(const nn::CRef<float>& u) { return u.array().tanh().matrix(); }
float unit(double v, double half) { return float(std::clamp(v / half, -1.0, 1.0)); }
}  // namespace

ArbitraryTd3Agent::ArbitraryTd3Agent(const AgentConfig& c, const ObservationConfig& observation,
                                     const WorkspaceConfig& workspace, const TaskConfig& task,
                                     const PrimitiveConfig& bounds)
    : config_(c), bounds_(bounds), obs_(observation, workspace, task),
      flat_(obs_, c.baseline.max_objects) {
  const PerObjectTd3Config& o = c.td3;
  const bool ln = o.actor.layer_norm;
  const int dim = flat_.dim();
  actor_ = std::make_unique<td3::Net>(dim, c.baseline.actor_hidden, kAction, ln, o.actor_lr);
  actor_target_ = std::make_unique<td3::Net>(dim, c.baseline.actor_hidden, kAction, ln, 0.0);
  actor_->net.init(o.seed);
  nn::soft_update(actor_target_->net, actor_->net, 1.0);
  for (int i = 0; i < 2; ++i) {
    q_[i] = std::make_unique<td3::Net>(dim + kView, c.baseline.critic_hidden, 1, ln, o.critic_lr);
    q_target_[i] = std::make_unique<td3::Net>(dim + kView, c.baseline.critic_hidden, 1, ln, 0.0);
    q_[i]->net.init(o.seed + 1 + i);
    nn::soft_update(q_target_[i]->net, q_[i]->net, 1.0);
  }
  state_.resize(dim);
  slidable_.resize(flat_.max_objects());
}

ArbitraryTd3Agent::~ArbitraryTd3Agent() = default;

PressAction ArbitraryTd3Agent::to_press(const float* a, Vec2 half) const {
  return {{a[0] * half.x, a[1] * half.y}, td3::from_unit_distance(bounds_, a[2]),
          std::numbers::pi * a[3]};
}

void ArbitraryTd3Agent::critic_view(const nn::CRef<float>& a, nn::Mat<float>& in,
                                    int dim) const {
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    in(dim, j) = a(0, j);
    in(dim + 1, j) = a(1, j);
    td3::critic_view(a(2, j), a(3, j), &in(dim + 2, j));
  }
}

AgentAction ArbitraryTd3Agent::act(const SlideEnv& env, const Exploration& explore,
                                   std::mt19937_64& rng) {
  flat_.build(env.scene(), env.states(), state_.data(), slidable_.data());
  const Eigen::Map<const nn::Mat<float>> s(state_.data(), flat_.dim(), 1);
  nn::Mat<float> a = squash(actor_->net.forward(s));
  if (explore.epsilon > 0 && uniform01(rng) < explore.epsilon) {
    for (int r = 0; r < kAction; ++r) a(r, 0) = float(2 * uniform01(rng) - 1);
  } else if (explore.delta > 0) {
    for (int r = 0; r < 3; ++r) {
      a(r, 0) = std::clamp(a(r, 0) + float(explore.delta * standard_normal(rng)), -1.f, 1.f);
    }
    a(3, 0) = td3::wrap_unit(a(3, 0) + float(explore.delta * standard_normal(rng)));
  }
  const TableSpec& t = env.scene().table;
  return {{}, to_press(a.data(), {0.5 * t.size_x, 0.5 * t.size_y})};
}

std::optional<AgentAction> ArbitraryTd3Agent::random_action(const SlideEnv& env,
                                                            std::mt19937_64& rng) {
  float a[kAction];
  for (float& v : a) v = float(2 * uniform01(rng) - 1);
  const TableSpec& t = env.scene().table;
  return AgentAction{{}, to_press(a, {0.5 * t.size_x, 0.5 * t.size_y})};
}

void ArbitraryTd3Agent::targets(const FlatBatch& b, std::mt19937_64& rng,
                                std::vector<float>& y) {
  const int dim = flat_.dim();
  nn::Mat<float> a = squash(actor_target_->net.forward(b.s_next));
  const double clip = config_.td3.target_noise_clip;
  const auto noise = [&] {
    return float(std::clamp(config_.td3.target_noise * standard_normal(rng), -clip, clip));
  };
  for (int j = 0; j < b.size(); ++j) {
    for (int r = 0; r < 3; ++r) a(r, j) = std::clamp(a(r, j) + noise(), -1.0f, 1.0f);
    a(3, j) = td3::wrap_unit(a(3, j) + noise());
  }
  nn::Mat<float> in(dim + kView, b.size());
  in.topRows(dim) = b.s_next;
  critic_view(a, in, dim);
  const nn::Mat<float> q1 = q_target_[0]->net.forward(in);
  const nn::Mat<float> q2 = q_target_[1]->net.forward(in);
  y.resize(b.size());
  for (int j = 0; j < b.size(); ++j) {
    y[j] = b.reward[j] + b.discount[j] * std::min(q1(0, j), q2(0, j));  // discount 0: terminal
  }
}

double ArbitraryTd3Agent::critic_step(const FlatBatch& b, const std::vector<float>& y,
                                      UpdateStats& stats) {
  const int dim = flat_.dim();
  nn::Mat<float> a(kAction, b.size());
  for (int j = 0; j < b.size(); ++j) {
    const PressAction& p = b.primitive[j];
    a(0, j) = unit(p.point.x, b.half_table[j].x);
    a(1, j) = unit(p.point.y, b.half_table[j].y);
    a(2, j) = td3::to_unit_distance(bounds_, p.distance);
    a(3, j) = td3::wrap_unit(float(p.angle / std::numbers::pi));
  }
  nn::Mat<float> in(dim + kView, b.size()), grad;
  in.topRows(dim) = b.s;
  critic_view(a, in, dim);
  const Eigen::Map<const nn::Mat<float>> target(y.data(), 1, b.size());
  double loss = 0;
  for (int i = 0; i < 2; ++i) {
    q_[i]->net.zero_grad();
    const auto q = q_[i]->net.forward(in);
    if (i == 0) stats.q_mean = q.mean();
    loss += nn::mse_loss<float>(q, target, grad);
    q_[i]->net.backward(grad, /*need_dx=*/false);
    const double norm = q_[i]->step(config_.td3.grad_clip, stats.skipped_steps);
    if (i == 0) stats.critic_grad_norm = norm;
  }
  return loss;
}

double ArbitraryTd3Agent::actor_step(const FlatBatch& b, int& skipped) {
  const int dim = flat_.dim(), n = b.size();
  actor_->net.zero_grad();
  const nn::Mat<float> u = actor_->net.forward(b.s);
  const nn::Mat<float> a = squash(u);
  nn::Mat<float> in(dim + kView, n);
  in.topRows(dim) = b.s;
  critic_view(a, in, dim);
  q_[0]->net.zero_grad();
  const auto q = q_[0]->net.forward(in);
  const float reg = float(config_.td3.preact_penalty);
  const double loss = -q.mean() + reg * u.squaredNorm() / n;
  const nn::Mat<float> dy = nn::Mat<float>::Constant(1, n, -1.0f / float(n));
  const nn::Mat<float> d_in = q_[0]->net.backward(dy, /*need_dx=*/true);
  nn::Mat<float> du(kAction, n);
  for (int j = 0; j < n; ++j) {
    for (int r = 0; r < 2; ++r) {
      du(r, j) = d_in(dim + r, j) * (1 - a(r, j) * a(r, j)) + 2 * reg * u(r, j) / n;
    }
    td3::chain_to_preact(&d_in(dim + 2, j), a(2, j), a(3, j), 2 * reg * u(2, j) / n,
                         2 * reg * u(3, j) / n, du(2, j), du(3, j));
  }
  actor_->net.backward(du, /*need_dx=*/false);
  q_[0]->net.zero_grad();  // the actor loss must not move the critic
  actor_->step(config_.td3.grad_clip, skipped);
  return loss;
}

UpdateStats ArbitraryTd3Agent::update(const std::vector<Transition>& transitions,
                                      std::mt19937_64& rng) {
  build_flat_batch(flat_, transitions, batch_);
  UpdateStats stats;
  std::vector<float> y;
  targets(batch_, rng, y);
  double sum = 0;
  for (float v : y) sum += v;
  stats.target_mean = y.empty() ? 0 : sum / y.size();
  stats.critic_loss = critic_step(batch_, y, stats);
  ++updates_;
  if (updates_ % config_.td3.policy_delay == 0) {
    stats.actor_loss = actor_step(batch_, stats.skipped_steps);
    stats.actor_updated = true;
    nn::soft_update(actor_target_->net, actor_->net, config_.td3.tau);
    for (int i = 0; i < 2; ++i) nn::soft_update(q_target_[i]->net, q_[i]->net, config_.td3.tau);
  }
  return stats;
}

void ArbitraryTd3Agent::save(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  actor_->save(dir, "actor");
  actor_target_->save(dir, "actor_target");
  for (int i = 0; i < 2; ++i) {
    q_[i]->save(dir, "critic" + std::to_string(i + 1));
    q_target_[i]->save(dir, "critic" + std::to_string(i + 1) + "_target");
  }
  td3::write_agent_file(dir, "arbitrary_td3", updates_);
}

void ArbitraryTd3Agent::load(const std::filesystem::path& dir) {
  const int64_t updates = td3::read_agent_file(dir, "arbitrary_td3");
  actor_->load(dir, "actor");
  actor_target_->load(dir, "actor_target");
  for (int i = 0; i < 2; ++i) {
    q_[i]->load(dir, "critic" + std::to_string(i + 1));
    q_target_[i]->load(dir, "critic" + std::to_string(i + 1) + "_target");
  }
  updates_ = updates;
}

std::vector<ActingNetwork> ArbitraryTd3Agent::acting_networks() {
  return {{"actor", &actor_->net}};
}

}  // namespace flatslide
