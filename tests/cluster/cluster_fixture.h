// Shared set-up of the distributed cores' tests: the default world and a
// small, fast learner model (networks narrow, masks small).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "flatslide/actor.h"
#include "flatslide/app_config.h"
#include "flatslide/learner.h"

namespace flatslide::testing_support {

inline AppConfig world() { return load_app_config(default_app_config_path()); }

inline PerObjectTd3Config small_agent() {
  PerObjectTd3Config c;
  c.actor = {{32, 32}, {32}, false};
  c.critic = {{32, 32}, {32}, false};
  return c;
}

// The paper's agent with `c`'s networks, for the default world.
inline std::unique_ptr<Agent> small_learned(const PerObjectTd3Config& c = small_agent()) {
  const AppConfig app = world();
  return make_agent(AgentConfig{Algorithm::kPerObjectTd3, c, {}}, ObservationConfig{},
                    app.sim.workspace, app.task, app.sim.primitive);
}

// Any algorithm with small networks (baselines: 2 object slots, as
// fixed_actor's scenes), for the default world.
inline std::unique_ptr<Agent> small_agent_of(Algorithm algorithm) {
  AgentConfig c{algorithm, small_agent(), {}};
  c.baseline = {2, {32, 32}, {32, 32}};
  const AppConfig app = world();
  return make_agent(c, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
}

inline ActorModel small_actor_model() {
  ActorModel m;
  m.replay.n_step = 2;
  m.curriculum.max_objects = 4;
  return m;
}

inline LearnerModel small_learner_model() {
  LearnerModel m;
  m.curriculum.max_objects = 4;
  return m;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace flatslide::testing_support
