// Q-TD3 (qtd3_agent.h).
#include "flatslide/qtd3_agent.h"

#include <cmath>
#include <limits>

#include "flatslide/random.h"
#include "td3_math.h"

namespace flatslide {

namespace {
std::vector<int> all_columns(int n) {
  std::vector<int> q(n);
  for (int j = 0; j < n; ++j) q[j] = j;
  return q;
}
}  // namespace

QTd3Agent::QTd3Agent(const AgentConfig& c, const ObservationConfig& observation,
                     const WorkspaceConfig& workspace, const TaskConfig& task,
                     const PrimitiveConfig& bounds)
    : config_(c.td3), obs_(observation, workspace, task),
      td3_(obs_.object_dim(), c.td3, bounds),
      psi_(obs_.object_dim(), 0, 1, c.td3.critic),
      psi_target_(obs_.object_dim(), 0, 1, c.td3.critic),
      psi_opt_(psi_, {c.td3.critic_lr}), builder_(obs_, td3_) {
  psi_.init(c.td3.seed + 3);
  psi_target_.soft_update_from(psi_, 1.0);
}

AgentAction QTd3Agent::act(const SlideEnv& env, const Exploration& explore,
                           std::mt19937_64& rng) {
  const int n = static_cast<int>(env.states().size());
  columns_.resize(static_cast<size_t>(n) * obs_.object_dim());
  obs_.build(env.scene(), env.states(), columns_.data());
  AgentAction out;
  const Eigen::Map<const nn::Mat<float>> xs(columns_.data(), obs_.object_dim(), n);
  const std::vector<int> offsets = {0, n};
  query_ = all_columns(n);
  empty_.resize(0, n);
  const nn::Mat<float> q = psi_.forward(xs, offsets, query_, empty_);
  std::vector<int> slidable;
  int best = -1;
  for (int j = 0; j < n; ++j) {
    if (!ObservationBuilder::slidable(columns_.data() + size_t(j) * obs_.object_dim())) continue;
    slidable.push_back(j);
    if (best < 0 || q(0, j) > q(0, best)) best = j;
  }
  if (best < 0) return out;  // nothing slidable: a wasted step
  if (explore.epsilon > 0 && uniform01(rng) < explore.epsilon) {
    best = slidable[uniform_index(rng, slidable.size())];
  }
  const nn::Mat<float> a = PerObjectTd3Agent::squash(td3_.actor_.forward(xs, offsets, query_, empty_));
  ActionChoice choice;
  choice.object = best;
  choice.a_d = a(0, best);
  choice.a_theta = a(1, best);
  if (explore.delta > 0) {
    choice.a_d = std::clamp(choice.a_d + float(explore.delta * standard_normal(rng)), -1.f, 1.f);
    choice.a_theta = td3::wrap_unit(choice.a_theta + float(explore.delta * standard_normal(rng)));
  }
  out.slide = td3_.to_slide(choice);
  return out;
}

void QTd3Agent::targets(const AgentBatch& b, std::mt19937_64& rng, std::vector<float>& y_omega,
                        std::vector<float>& y_psi) {
  const int n = static_cast<int>(b.x_next.cols());
  query_ = all_columns(n);
  empty_.resize(0, n);
  const nn::Mat<float> qp = psi_target_.forward(b.x_next, b.offsets_next, query_, empty_);
  std::vector<int> chosen;  // k'* per state with a slidable object
  std::vector<int> state_of;
  y_psi.assign(b.size(), 0.0f);
  for (int s = 0; s < b.size(); ++s) {
    int best = -1;
    for (int j = b.offsets_next[s]; j < b.offsets_next[s + 1]; ++j) {
      if (!ObservationBuilder::slidable(b.x_next.col(j).data())) continue;
      if (best < 0 || qp(0, j) > qp(0, best)) best = j;
    }
    const bool bootstrap = best >= 0 && b.discount[s] > 0;
    y_psi[s] = b.reward[s] + (bootstrap ? b.discount[s] * qp(0, best) : 0.0f);
    if (bootstrap) {
      chosen.push_back(best);
      state_of.push_back(s);
    }
  }
  y_omega.assign(b.reward.begin(), b.reward.end());
  if (chosen.empty()) return;
  const int m = static_cast<int>(chosen.size());
  empty_.resize(0, m);
  nn::Mat<float> a =
      PerObjectTd3Agent::squash(td3_.actor_target_.forward(b.x_next, b.offsets_next, chosen, empty_));
  const double clip = config_.target_noise_clip;
  for (int i = 0; i < m; ++i) {
    const auto noise = [&] {
      return float(std::clamp(config_.target_noise * standard_normal(rng), -clip, clip));
    };
    a(0, i) = std::clamp(a(0, i) + noise(), -1.0f, 1.0f);
    a(1, i) = td3::wrap_unit(a(1, i) + noise());
  }
  nn::Mat<float> extra;
  td3_.critic_in_.build(a, b.x_next, chosen, extra);
  const nn::Mat<float> q1 = td3_.q1_target_.forward(b.x_next, b.offsets_next, chosen, extra);
  const nn::Mat<float> q2 = td3_.q2_target_.forward(b.x_next, b.offsets_next, chosen, extra);
  for (int i = 0; i < m; ++i) {
    const int s = state_of[i];
    y_omega[s] += b.discount[s] * std::min(q1(0, i), q2(0, i));
  }
}

double QTd3Agent::psi_step(const AgentBatch& b, const std::vector<float>& y, int& skipped) {
  empty_.resize(0, b.size());
  psi_.zero_grad();
  const auto q = psi_.forward(b.x, b.offsets, b.executed, empty_);
  const Eigen::Map<const nn::Mat<float>> target(y.data(), 1, b.size());
  const double loss = nn::mse_loss<float>(q, target, grad_);
  psi_.backward(grad_);
  if (std::isfinite(nn::clip_grad_norm(psi_.params(), config_.grad_clip))) psi_opt_.step();
  else ++skipped;
  return loss;
}

UpdateStats QTd3Agent::update(const std::vector<Transition>& transitions, std::mt19937_64& rng) {
  builder_.build(transitions, batch_);
  UpdateStats stats;
  std::vector<float> y_omega, y_psi;
  targets(batch_, rng, y_omega, y_psi);
  double sum = 0;
  for (float v : y_omega) sum += v;
  stats.target_mean = batch_.size() > 0 ? sum / batch_.size() : 0;
  // critic_loss: Q_omega's (sum of the twins'), plus Q_psi's.
  stats.critic_loss = td3_.critic_step(batch_, y_omega, stats) + psi_step(batch_, y_psi, stats.skipped_steps);
  ++td3_.updates_;
  if (td3_.updates_ % config_.policy_delay == 0) {
    stats.actor_loss = td3_.actor_step(batch_, stats);
    stats.actor_updated = true;
    td3_.actor_target_.soft_update_from(td3_.actor_, config_.tau);
    td3_.q1_target_.soft_update_from(td3_.q1_, config_.tau);
    td3_.q2_target_.soft_update_from(td3_.q2_, config_.tau);
    psi_target_.soft_update_from(psi_, config_.tau);
  }
  return stats;
}

void QTd3Agent::save(const std::filesystem::path& dir) {
  td3_.save(dir);  // the six networks, optimizers, agent.txt
  save_set_net(dir, "chooser", psi_, &psi_opt_);
  save_set_net(dir, "chooser_target", psi_target_);
  std::ofstream(dir / "algorithm.txt") << "qtd3\n";
}

void QTd3Agent::load(const std::filesystem::path& dir) {
  std::ifstream in(dir / "algorithm.txt");
  std::string name;
  if (!(in >> name) || name != "qtd3") {
    throw std::runtime_error((dir / "algorithm.txt").string() + ": not a Q-TD3 checkpoint");
  }
  td3_.load(dir);
  load_set_net(dir, "chooser", psi_, &psi_opt_);
  load_set_net(dir, "chooser_target", psi_target_);
}

}  // namespace flatslide
