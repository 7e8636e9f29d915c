// Baselines P-DQN (Xiong et al. 2018, the paper's [29]) and MP-DQN (Bester
// et al. 2019, [3]) on the parameterized action (k, d, theta), over the flat
// padded state of flat_state.h (K = max_objects slots).
//
// Actor x(s): MLP(flat s) -> 2K pre-activations u; a = tanh(u) gives every
//   slot's (a_d, a_theta) at once (units as PerObjectTd3Agent's), with the same
//   pre-activation penalty preact_penalty * mean(u^2) over the real slots.
// Q-network: MLP([flat s; p_1 ... p_K]) -> K values, p_j = (a_d, cos theta,
//   sin theta) of slot j, zero for padded slots (so padding never moves a
//   real object's Q).
//   P-DQN: one pass with every real slot's parameters.
//   MP-DQN (multipass): pass j sees only p_j (others zeroed) and gives Q_j
//   (output j of pass j): Q_j no longer depends on the other objects'
//   parameters, the false gradients MP-DQN removes. Passes are run for the
//   real slots only.
// Choice: k* = argmax_j Q_j over slidable real slots; epsilon-greedy over k,
//   Gaussian delta on the chosen (a_d, a_theta).
// Learning (as published: one Q, no twin, no policy delay, no target
//   smoothing; targets by Polyak tau each update):
//   y = r + discount * max_j' Q'_j'(s', x'(s')) over slidable slots of s'.
//   Q loss at the executed slot k. The replay stores only the executed
//   object's parameters, so P-DQN's other slots get the current actor's
//   parameters (our reading; the original stored all K). MP-DQN's pass k
//   needs none of them.
//   Actor loss: -(1/B) sum_b sum_{j slidable} Q_j(s_b, x(s_b)), Q fixed.
#pragma once

#include <memory>

#include "flatslide/agent.h"
#include "flatslide/flat_state.h"

namespace flatslide {

namespace td3 {
struct Net;
}

class PdqnAgent : public Agent {
 public:
  PdqnAgent(const AgentConfig& config, const ObservationConfig& observation,
            const WorkspaceConfig& workspace, const TaskConfig& task,
            const PrimitiveConfig& bounds, bool multipass);
  ~PdqnAgent() override;

  Algorithm algorithm() const override {
    return multipass_ ? Algorithm::kMpdqn : Algorithm::kPdqn;
  }
  AgentAction act(const SlideEnv& env, const Exploration& explore,
                  std::mt19937_64& rng) override;
  UpdateStats update(const std::vector<Transition>& batch, std::mt19937_64& rng) override;
  void save(const std::filesystem::path& dir) override;
  void load(const std::filesystem::path& dir) override;
  int64_t updates() const override { return updates_; }
  // The parameter network proposes every slot's (d, theta), Q picks the slot.
  std::vector<ActingNetwork> acting_networks() override;
  std::string acting_architecture() override {
    return describe_acting_networks(*this, obs_.object_dim());
  }

  // Q_j of every slot for one flat state (dim floats) with actor actions,
  // and the actor's (a_d, a_theta) per slot (2 x K); for tests.
  nn::Mat<float> q_values(const float* flat_state, nn::Mat<float>* actions = nullptr);
  const FlatStateBuilder& flat() const { return flat_; }

 private:
  struct Passes;  // the Q-network's input columns and what each pass holds
  void build_passes(const nn::CRef<float>& s, const nn::CRef<float>& a,
                    const nn::CRef<float>& present, const std::vector<int>* only_slot,
                    Passes& p) const;
  nn::Mat<float> q_of(td3::Net& q, const Passes& p, int states);
  void targets(const FlatBatch& b, std::vector<float>& y);
  double critic_step(const FlatBatch& b, const std::vector<float>& y, UpdateStats& stats);
  double actor_step(const FlatBatch& b, int& skipped);

  AgentConfig config_;
  PrimitiveConfig bounds_;
  bool multipass_;
  ObservationBuilder obs_;
  FlatStateBuilder flat_;
  int k_;  // slots
  std::unique_ptr<td3::Net> actor_, actor_target_, q_, q_target_;
  int64_t updates_ = 0;
  FlatBatch batch_;
  std::vector<float> state_, slidable_;
};

}  // namespace flatslide
