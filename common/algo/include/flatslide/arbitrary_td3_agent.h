// Baseline ArbitraryTD3 (the paper's section 5.2): plain TD3 over the
// continuous press-and-drag primitive (c_x, c_y, d, theta): press at any
// table point, whatever lies there, and drag (SlideEnv::step(PressAction)).
//
// State: the flat padded state of flat_state.h (max_objects slots).
// Action a = tanh(u) in (-1, 1)^4 = (a_cx, a_cy, a_d, a_theta):
//   c_x = a_cx size_x / 2, c_y = a_cy size_y / 2 (m, table frame: the whole
//   table top), d and theta as PerObjectTd3Agent's units.
// Actor MLP(s) -> 4 (pre-activation penalty as ours); twin critics
//   MLP([s; a_cx, a_cy, a_d, cos theta, sin theta]) -> 1.
// TD3: y = r + discount * min_i Q'_i(s', clip(pi'(s') + clip(N(0, sigma),
//   +-c))) (theta wrapped, the others clipped to [-1, 1]); critic loss at
//   the executed action, actor loss -mean Q1(s, pi(s)), delayed actor and
//   target updates, Polyak tau, gradient clipping: all PerObjectTd3Config's values.
// Exploration: with probability epsilon a uniformly random action, else
//   Gaussian delta on all four units. Warm-up: uniformly random presses.
// Slide transitions (expert demonstrations) are read as presses at the slid
// object's centroid, which is what a slide is.
#pragma once

#include <memory>

#include "flatslide/agent.h"
#include "flatslide/flat_state.h"

namespace flatslide {

namespace td3 {
struct Net;
}

class ArbitraryTd3Agent : public Agent {
 public:
  ArbitraryTd3Agent(const AgentConfig& config, const ObservationConfig& observation,
                    const WorkspaceConfig& workspace, const TaskConfig& task,
                    const PrimitiveConfig& bounds);
  ~ArbitraryTd3Agent() override;

  Algorithm algorithm() const override { return Algorithm::kArbitraryTd3; }
  AgentAction act(const SlideEnv& env, const Exploration& explore,
                  std::mt19937_64& rng) override;
  std::optional<AgentAction> random_action(const SlideEnv& env, std::mt19937_64& rng) override;
  UpdateStats update(const std::vector<Transition>& batch, std::mt19937_64& rng) override;
  void save(const std::filesystem::path& dir) override;
  void load(const std::filesystem::path& dir) override;
  int64_t updates() const override { return updates_; }
  // The actor alone: it outputs the press point and the drag.
  std::vector<ActingNetwork> acting_networks() override;
  std::string acting_architecture() override {
    return describe_acting_networks(*this, obs_.object_dim());
  }

 private:
  PressAction to_press(const float* a, Vec2 half_table) const;
  void critic_view(const nn::CRef<float>& a, nn::Mat<float>& in, int dim) const;
  void targets(const FlatBatch& b, std::mt19937_64& rng, std::vector<float>& y);
  double critic_step(const FlatBatch& b, const std::vector<float>& y, UpdateStats& stats);
  double actor_step(const FlatBatch& b, int& skipped);

  AgentConfig config_;
  PrimitiveConfig bounds_;
  ObservationBuilder obs_;
  FlatStateBuilder flat_;
  std::unique_ptr<td3::Net> actor_, actor_target_, q_[2], q_target_[2];
  int64_t updates_ = 0;
  FlatBatch batch_;
  std::vector<float> state_, slidable_;
};

}  // namespace flatslide
