// The paper's method behind the Agent interface (agent.h): an PerObjectTd3Agent with
// its own ObservationBuilder and BatchBuilder. Acting and updating are those
// of AgentPolicy + BatchBuilder + PerObjectTd3Agent::update, call for call, so a run
// through this adapter equals one through those classes; the checkpoint is
// PerObjectTd3Agent::save's (unchanged layout).
#pragma once

#include <algorithm>

#include "flatslide/agent.h"
#include "flatslide/batch_builder.h"

namespace flatslide {

class PerObjectTd3Learner : public Agent {
 public:
  PerObjectTd3Learner(const PerObjectTd3Config& config, const ObservationConfig& observation,
              const WorkspaceConfig& workspace, const TaskConfig& task,
              const PrimitiveConfig& bounds)
      : obs_(observation, workspace, task), agent_(obs_.object_dim(), config, bounds),
        builder_(obs_, agent_) {}

  Algorithm algorithm() const override { return Algorithm::kPerObjectTd3; }
  AgentAction act(const SlideEnv& env, const Exploration& explore,
                  std::mt19937_64& rng) override;
  UpdateStats update(const std::vector<Transition>& batch, std::mt19937_64& rng) override {
    return update(batch, 0, rng);
  }
  UpdateStats update(const std::vector<Transition>& batch, size_t demo_rows,
                     std::mt19937_64& rng) override {
    builder_.build(batch, batch_);
    batch_.demo_rows = static_cast<int>(std::min(demo_rows, batch.size()));
    return agent_.update(batch_, rng);
  }
  void save(const std::filesystem::path& dir) override { agent_.save(dir); }
  void load(const std::filesystem::path& dir) override { agent_.load(dir); }
  int64_t updates() const override { return agent_.updates(); }
  // pi and Q1 (Q1 picks k* = argmax_k Q1); the architecture id of the
  // weights topic's first version ("ours/v1;..."), kept so that published
  // weights stay readable across this rename.
  std::vector<ActingNetwork> acting_networks() override {
    return {{"actor.enc", &agent_.actor().encoder()},
            {"actor.head", &agent_.actor().head()},
            {"critic1.enc", &agent_.critic(0).encoder()},
            {"critic1.head", &agent_.critic(0).head()}};
  }
  std::string acting_architecture() override {
    return "ours/v1;object_dim=" + std::to_string(agent_.actor().object_dim()) +
           ";actor=" + agent_.actor().describe() + ";critic1=" + agent_.critic(0).describe();
  }

  PerObjectTd3Agent& td3_agent() { return agent_; }
  ObservationBuilder& observations() { return obs_; }

 private:
  ObservationBuilder obs_;
  PerObjectTd3Agent agent_;
  BatchBuilder builder_;
  AgentBatch batch_;
  std::vector<float> columns_;
};

}  // namespace flatslide
