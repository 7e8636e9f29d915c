#include "flatslide/per_object_td3_agent.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include "flatslide/behaviour_clone.h"
#include "flatslide/observation.h"
#include "flatslide/random.h"
#include "td3_math.h"

namespace flatslide {

using td3::wrap_unit;

namespace {
constexpr int kActionDim = 2;  // (a_d, a_theta)

std::vector<int> all_columns(int n) {
  std::vector<int> q(n);
  for (int j = 0; j < n; ++j) q[j] = j;
  return q;
}
// The objects of `slidable` the veto keeps, or all of them when it keeps none.
std::vector<int> without_vetoed(const std::vector<int>& slidable, const nn::Mat<float>& a,
                                const ActVeto& veto) {
  std::vector<int> kept;
  for (int j : slidable) {
    if (!veto(j, a(0, j), a(1, j))) kept.push_back(j);
  }
  return kept.empty() ? slidable : kept;
}
}  // namespace

PerObjectTd3Agent::PerObjectTd3Agent(int object_dim, const PerObjectTd3Config& config, const PrimitiveConfig& bounds)
    : config_(config),
      bounds_(bounds),
      object_dim_(object_dim),
      critic_in_(config.critic_displacement, bounds.d_min, bounds.d_max),
      actor_(object_dim, 0, kActionDim, config.actor),
      actor_target_(object_dim, 0, kActionDim, config.actor),
      q1_(object_dim, critic_in_.rows(), 1, config.critic),
      q2_(object_dim, critic_in_.rows(), 1, config.critic),
      q1_target_(object_dim, critic_in_.rows(), 1, config.critic),
      q2_target_(object_dim, critic_in_.rows(), 1, config.critic),
      actor_opt_(actor_, {config.actor_lr}),
      critic1_opt_(q1_, {config.critic_lr}),
      critic2_opt_(q2_, {config.critic_lr}) {
  actor_.init(config.seed);
  q1_.init(config.seed + 1);
  q2_.init(config.seed + 2);
  actor_target_.soft_update_from(actor_, 1.0);
  q1_target_.soft_update_from(q1_, 1.0);
  q2_target_.soft_update_from(q2_, 1.0);
}

nn::Mat<float> PerObjectTd3Agent::squash(const nn::CRef<float>& u) { return u.array().tanh().matrix(); }


ActionChoice PerObjectTd3Agent::act(const float* x, int n, const Exploration& explore,
                                    std::mt19937_64& rng, const ActVeto& veto) {
  ActionChoice c;
  if (n <= 0) return c;
  const Eigen::Map<const nn::Mat<float>> xs(x, object_dim_, n);
  const std::vector<int> offsets = {0, n};
  query_ = all_columns(n);
  empty_.resize(0, n);
  nn::Mat<float> a = squash(actor_.forward(xs, offsets, query_, empty_));
  critic_in_.build(a, xs, query_, extra_);
  const auto q = q1_.forward(xs, offsets, query_, extra_);
  std::vector<float> score(q.data(), q.data() + n);
  std::vector<int> slidable;
  for (int j = 0; j < n; ++j) {
    if (ObservationBuilder::slidable(x + static_cast<size_t>(j) * object_dim_)) {
      slidable.push_back(j);
    }
  }
  if (slidable.empty()) return c;
  if (!config_.search_d.empty() || !config_.search_theta.empty()) {
    search_around(xs, offsets, slidable, a, score);
  }
  c.proposals.assign(a.data(), a.data() + a.size());
  if (veto) slidable = without_vetoed(slidable, a, veto);
  c.q.assign(n, std::numeric_limits<float>::quiet_NaN());
  for (int j : slidable) {
    c.q[j] = score[j];
    if (c.object < 0 || score[j] > score[c.object]) c.object = j;
  }
  if (explore.epsilon > 0 && uniform01(rng) < explore.epsilon) {
    c.object = slidable[uniform_index(rng, slidable.size())];
  }
  c.a_d = a(0, c.object);
  c.a_theta = a(1, c.object);
  if (explore.delta > 0) {
    c.a_d = std::clamp(c.a_d + float(explore.delta * standard_normal(rng)), -1.0f, 1.0f);
    c.a_theta = wrap_unit(c.a_theta + float(explore.delta * standard_normal(rng)));
  }
  return c;
}

void PerObjectTd3Agent::search_around(const nn::CRef<float>& x, const std::vector<int>& offsets,
                              const std::vector<int>& slidable, nn::Mat<float>& a,
                              std::vector<float>& score) {
  const std::vector<float> sd = td3::with_signs(config_.search_d);
  const std::vector<float> st = td3::with_signs(config_.search_theta);
  const int per = static_cast<int>(sd.size() * st.size());
  const int count = per * static_cast<int>(slidable.size());
  query_.clear();
  nn::Mat<float> cand(kActionDim, count);
  for (int j : slidable) {
    for (float dd : sd) {
      for (float dt : st) {
        const auto col = static_cast<Eigen::Index>(query_.size());
        cand(0, col) = std::clamp(a(0, j) + dd, -1.0f, 1.0f);
        cand(1, col) = wrap_unit(a(1, j) + dt);
        query_.push_back(j);
      }
    }
  }
  critic_in_.build(cand, x, query_, extra_);
  const auto q1 = q1_.forward(x, offsets, query_, extra_);
  const std::vector<float> v1(q1.data(), q1.data() + count);
  const auto q2 = q2_.forward(x, offsets, query_, extra_);
  for (size_t i = 0; i < slidable.size(); ++i) {
    int best = -1;
    float best_value = 0;
    for (int m = 0; m < per; ++m) {
      const int col = static_cast<int>(i) * per + m;
      const float v = std::min(v1[col], q2(0, col));
      if (best < 0 || v > best_value) best = col, best_value = v;
    }
    a.col(slidable[i]) = cand.col(best);
    score[slidable[i]] = best_value;
  }
}

SlideAction PerObjectTd3Agent::to_slide(const ActionChoice& c) const {
  const double d = bounds_.d_min + 0.5 * (c.a_d + 1.0) * (bounds_.d_max - bounds_.d_min);
  return {c.object, d, std::numbers::pi * c.a_theta};
}

void PerObjectTd3Agent::encode(double distance, double angle, float& a_d, float& a_theta) const {
  const double span = bounds_.d_max - bounds_.d_min;
  a_d = span > 0 ? float(std::clamp(2 * (distance - bounds_.d_min) / span - 1, -1.0, 1.0)) : 0.f;
  a_theta = wrap_unit(float(angle / std::numbers::pi));
}

void PerObjectTd3Agent::target_values(const AgentBatch& b, std::mt19937_64& rng,
                              std::vector<float>& y) {
  const int n = static_cast<int>(b.x_next.cols());
  query_ = all_columns(n);
  empty_.resize(0, n);
  nn::Mat<float> a = squash(actor_target_.forward(b.x_next, b.offsets_next, query_, empty_));
  const double clip = config_.target_noise_clip;
  for (int j = 0; j < n; ++j) {
    const auto noise = [&] {
      return float(std::clamp(config_.target_noise * standard_normal(rng), -clip, clip));
    };
    a(0, j) = std::clamp(a(0, j) + noise(), -1.0f, 1.0f);
    a(1, j) = wrap_unit(a(1, j) + noise());
  }
  critic_in_.build(a, b.x_next, query_, extra_);
  const nn::Mat<float> q1 = q1_target_.forward(b.x_next, b.offsets_next, query_, extra_);
  const nn::Mat<float> q2 = q2_target_.forward(b.x_next, b.offsets_next, query_, extra_);
  y.resize(b.size());
  for (int s = 0; s < b.size(); ++s) {
    float best = -std::numeric_limits<float>::infinity();
    for (int j = b.offsets_next[s]; j < b.offsets_next[s + 1]; ++j) {
      if (!ObservationBuilder::slidable(b.x_next.col(j).data())) continue;
      best = std::max(best, std::min(q1(0, j), q2(0, j)));
    }
    const bool bootstrap = std::isfinite(best) && b.discount[s] > 0;
    y[s] = b.reward[s] + (bootstrap ? b.discount[s] * best : 0.0f);
  }
}

std::vector<MarginRow> PerObjectTd3Agent::add_margin_queries(const AgentBatch& b,
                                                            nn::Mat<float>& actions) {
  const int rows = std::min(b.demo_rows, b.size());
  const int cols = b.offsets[rows];
  const std::vector<int> offsets(b.offsets.begin(), b.offsets.begin() + rows + 1);
  empty_.resize(0, cols);
  const nn::Mat<float> a =
      squash(actor_.forward(b.x.leftCols(cols), offsets, all_columns(cols), empty_));
  std::vector<MarginRow> out;
  std::vector<int> others;
  for (int s = 0; s < rows; ++s) {
    MarginRow row{s, static_cast<int>(query_.size()), 0};
    for (int j = b.offsets[s]; j < b.offsets[s + 1]; ++j) {
      if (j == b.executed[s] || !ObservationBuilder::slidable(b.x.col(j).data())) continue;
      query_.push_back(j);
      others.push_back(j);
      ++row.others;
    }
    out.push_back(row);
  }
  const auto base = actions.cols();
  actions.conservativeResize(kActionDim, base + static_cast<Eigen::Index>(others.size()));
  for (size_t i = 0; i < others.size(); ++i) actions.col(base + i) = a.col(others[i]);
  return out;
}

double PerObjectTd3Agent::critic_step(const AgentBatch& b, const std::vector<float>& y,
                              UpdateStats& stats) {
  const int size = b.size();
  query_ = b.executed;
  nn::Mat<float> actions = b.action;
  std::vector<MarginRow> rows;
  if (config_.margin_weight > 0 && b.demo_rows > 0) rows = add_margin_queries(b, actions);
  critic_in_.build(actions, b.x, query_, extra_);
  const Eigen::Map<const nn::Mat<float>> target(y.data(), 1, size);
  double loss = 0;
  SetNet* nets[2] = {&q1_, &q2_};
  SetNetAdam* opts[2] = {&critic1_opt_, &critic2_opt_};
  nn::Mat<float> grad(1, query_.size());
  for (int i = 0; i < 2; ++i) {
    nets[i]->zero_grad();
    const auto q = nets[i]->forward(b.x, b.offsets, query_, extra_);
    const auto q_td = q.leftCols(size);
    if (i == 0) {
      stats.q_mean = q_td.mean();
      q_data_.assign(q.data(), q.data() + size);
    }
    loss += nn::mse_loss<float>(q_td, target, grad_);
    grad.setZero();
    grad.leftCols(size) = grad_;
    if (!rows.empty()) {
      const MarginResult m = large_margin(q.data(), static_cast<int>(q.size()), rows,
                                          config_.margin, config_.margin_weight);
      loss += m.loss;
      for (size_t j = 0; j < m.grad.size(); ++j) grad(0, j) += m.grad[j];
      if (i == 0) stats.margin_share = double(m.active) / rows.size();
    }
    nets[i]->backward(grad);
    const double norm = nn::clip_grad_norm(nets[i]->params(), config_.grad_clip);
    if (i == 0) stats.critic_grad_norm = norm;
    if (std::isfinite(norm)) opts[i]->step();
    else ++stats.skipped_steps;
  }
  return loss;
}

double PerObjectTd3Agent::clone_step(const AgentBatch& b, const nn::Mat<float>& a,
                             const nn::CRef<float>& q, nn::Mat<float>& d_a,
                             UpdateStats& stats) {
  if (config_.bc_weight <= 0 || b.size() == 0 || q_data_.size() != size_t(b.size())) return 0;
  std::vector<CloneSample> samples;
  std::vector<int> place;
  samples.reserve(b.size());
  for (int s = 0; s < b.size(); ++s) {
    const int p = position_[b.executed[s]];
    if (p < 0) continue;  // the executed object is not slidable in s (no proposal)
    samples.push_back({a(0, p), a(1, p), b.action(0, s), b.action(1, s), q_data_[s], q(0, p),
                       config_.bc_demo_unfiltered && s < b.demo_rows});
    place.push_back(p);
  }
  const CloneResult r = behaviour_clone(samples, config_.bc_weight);
  for (size_t i = 0; i < place.size(); ++i) {
    d_a(0, place[i]) += r.grad[i].d_a_d;
    d_a(1, place[i]) += r.grad[i].d_a_theta;
  }
  stats.bc_share = double(r.cloned) / b.size();
  return r.loss;
}

double PerObjectTd3Agent::actor_step(const AgentBatch& b, UpdateStats& stats) {
  query_.clear();
  position_.assign(b.x.cols(), -1);
  for (int j = 0; j < b.x.cols(); ++j) {
    if (!ObservationBuilder::slidable(b.x.col(j).data())) continue;
    position_[j] = static_cast<int>(query_.size());
    query_.push_back(j);
  }
  if (query_.empty()) return 0;
  const int count = static_cast<int>(query_.size());
  empty_.resize(0, count);
  actor_.zero_grad();
  const nn::Mat<float> u = actor_.forward(b.x, b.offsets, query_, empty_);
  const nn::Mat<float> a = squash(u);
  critic_in_.build(a, b.x, query_, extra_);
  q1_.zero_grad();
  const nn::Mat<float> q = q1_.forward(b.x, b.offsets, query_, extra_);
  const float reg = float(config_.preact_penalty);
  double loss = -q.mean() + reg * u.squaredNorm() / count;
  grad_.setConstant(1, count, -1.0f / float(count));
  const auto d_extra = q1_.backward(grad_);
  // Chain rule back to a, through the critic's action input.
  nn::Mat<float> d_a;
  critic_in_.backward(a, d_extra, d_a);
  loss += clone_step(b, a, q, d_a, stats);
  // Then through tanh to u, plus the pre-activation penalty.
  nn::Mat<float> d_u(kActionDim, count);
  for (int j = 0; j < count; ++j) {
    for (int r = 0; r < kActionDim; ++r) {
      d_u(r, j) = d_a(r, j) * (1 - a(r, j) * a(r, j)) + 2 * reg * u(r, j) / count;
    }
  }
  actor_.backward(d_u);
  q1_.zero_grad();  // the actor loss must not move the critic
  if (std::isfinite(nn::clip_grad_norm(actor_.params(), config_.grad_clip))) actor_opt_.step();
  else ++stats.skipped_steps;
  return loss;
}

UpdateStats PerObjectTd3Agent::update(const AgentBatch& b, std::mt19937_64& rng) {
  UpdateStats stats;
  std::vector<float> y;
  target_values(b, rng, y);
  double sum = 0;
  for (float v : y) sum += v;
  stats.target_mean = b.size() > 0 ? sum / b.size() : 0;
  stats.critic_loss = critic_step(b, y, stats);
  ++updates_;
  if (updates_ % config_.policy_delay == 0) {
    stats.actor_loss = actor_step(b, stats);
    stats.actor_updated = true;
    actor_target_.soft_update_from(actor_, config_.tau);
    q1_target_.soft_update_from(q1_, config_.tau);
    q2_target_.soft_update_from(q2_, config_.tau);
  }
  return stats;
}

void PerObjectTd3Agent::save(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  save_set_net(dir, "actor", actor_, &actor_opt_);
  save_set_net(dir, "critic1", q1_, &critic1_opt_);
  save_set_net(dir, "critic2", q2_, &critic2_opt_);
  save_set_net(dir, "actor_target", actor_target_);
  save_set_net(dir, "critic1_target", q1_target_);
  save_set_net(dir, "critic2_target", q2_target_);
  std::ofstream(dir / "agent.txt") << "updates " << updates_ << "\n";
}

void PerObjectTd3Agent::load(const std::filesystem::path& dir) {
  std::ifstream in(dir / "agent.txt");
  std::string key;
  int64_t updates = -1;
  if (!(in >> key >> updates) || key != "updates" || updates < 0) {
    throw std::runtime_error((dir / "agent.txt").string() + ": expected 'updates N'");
  }
  load_set_net(dir, "actor", actor_, &actor_opt_);
  load_set_net(dir, "critic1", q1_, &critic1_opt_);
  load_set_net(dir, "critic2", q2_, &critic2_opt_);
  load_set_net(dir, "actor_target", actor_target_);
  load_set_net(dir, "critic1_target", q1_target_);
  load_set_net(dir, "critic2_target", q2_target_);
  updates_ = updates;
}

}  // namespace flatslide
