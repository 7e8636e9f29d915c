// Baseline Q-TD3 (the paper's section 5.2): the paper's weight-sharing
// networks and TD3, but the object is chosen by an auxiliary Q-network
// Q_psi instead of by the critic Q_omega. Our reading of the paper's two
// sentences, written down here:
//   - pi(s, o^k) and the twin critics Q_omega_i(s, o^k, x^k) are exactly
//     PerObjectTd3Agent's (same SetNets, units, actor loss over every slidable
//     object, delay, smoothing, clipping); Q_omega is used for the actor's
//     gradient and for its own TD target only, never to choose k.
//   - Q_psi(s, o^k) is a SetNet with no action input (the critic's shape,
//     extra_dim 0): the value of sliding object k, whatever the parameters.
//     Acting: k* = argmax_k Q_psi(s, o^k) over slidable objects, x = pi(s,
//     o^k*) (epsilon-greedy over k, Gaussian delta on x, as ours).
//   - Targets: k'* = argmax_k' Q'_psi(s', o^k') (target network);
//       y_omega = r + discount * min_i Q'_omega_i(s', o^k'*, smoothed pi'(s', o^k'*))
//       y_psi   = r + discount * max_k' Q'_psi(s', o^k')   (a DQN over objects)
//     each network regressed at the executed object k. Q'_psi follows Q_psi
//     by Polyak tau at every actor update, like the other targets.
#pragma once

#include "flatslide/agent.h"
#include "flatslide/batch_builder.h"

namespace flatslide {

class QTd3Agent : public Agent {
 public:
  QTd3Agent(const AgentConfig& config, const ObservationConfig& observation,
            const WorkspaceConfig& workspace, const TaskConfig& task,
            const PrimitiveConfig& bounds);

  Algorithm algorithm() const override { return Algorithm::kQtd3; }
  AgentAction act(const SlideEnv& env, const Exploration& explore,
                  std::mt19937_64& rng) override;
  UpdateStats update(const std::vector<Transition>& batch, std::mt19937_64& rng) override;
  void save(const std::filesystem::path& dir) override;
  void load(const std::filesystem::path& dir) override;
  int64_t updates() const override { return td3_.updates(); }
  // pi proposes, Q_psi picks the object.
  std::vector<ActingNetwork> acting_networks() override {
    return {{"actor.enc", &td3_.actor().encoder()},
            {"actor.head", &td3_.actor().head()},
            {"psi.enc", &psi_.encoder()},
            {"psi.head", &psi_.head()}};
  }
  std::string acting_architecture() override {
    return describe_acting_networks(*this, obs_.object_dim());
  }
  SetNet& chooser() { return psi_; }

 private:
  void targets(const AgentBatch& b, std::mt19937_64& rng, std::vector<float>& y_omega,
               std::vector<float>& y_psi);
  double psi_step(const AgentBatch& b, const std::vector<float>& y, int& skipped);

  PerObjectTd3Config config_;
  ObservationBuilder obs_;
  PerObjectTd3Agent td3_;  // pi and Q_omega with their targets and optimizers
  SetNet psi_, psi_target_;
  SetNetAdam psi_opt_;
  BatchBuilder builder_;
  AgentBatch batch_;
  std::vector<float> columns_;
  nn::Mat<float> empty_, grad_;
  std::vector<int> query_;
};

}  // namespace flatslide
