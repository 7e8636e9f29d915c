// The one interface the trainer, tools and benchmarks use for every learning
// algorithm: the paper's method ("ours") and the four baselines of the
// paper's section 5.2 (P-DQN, MP-DQN, Q-TD3, ArbitraryTD3). Each agent owns
// its observation builder, turns sampled transitions (replay/transition.h)
// into its network batch itself, and saves/loads its networks, targets and
// optimizer states. Not thread-safe. Design notes: docs/learning.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "flatslide/env.h"
#include "flatslide/observation.h"
#include "flatslide/per_object_td3_agent.h"
#include "flatslide/rollout.h"
#include "flatslide/transition.h"

namespace flatslide {

enum class Algorithm { kPerObjectTd3, kPdqn, kMpdqn, kQtd3, kArbitraryTd3 };
// "ours", "pdqn", "mpdqn", "qtd3", "arbitrary_td3" (the config and --algo names).
std::string_view algorithm_name(Algorithm a);
std::optional<Algorithm> parse_algorithm(std::string_view name);
inline constexpr const char* kAlgorithmNames = "ours, pdqn, mpdqn, qtd3, arbitrary_td3";

// Settings of the baselines with a fixed-size input (P-DQN, MP-DQN,
// ArbitraryTD3: one flat vector for the whole state). States are padded to
// max_objects slots (zero columns, presence flag 0) and padded slots are
// masked out of every choice and every max; a state with more objects is an
// error (std::invalid_argument). The SetNet-based agents (ours, Q-TD3) ignore
// these. TD3 hyperparameters (rates, tau, delay, noise, clip, seed,
// layer_norm, preact_penalty) come from PerObjectTd3Config for every algorithm.
struct BaselineConfig {
  int max_objects = 9;                       // slots (the curriculum's maximum)
  std::vector<int> actor_hidden = {256, 256};   // widths, flat actor MLP
  std::vector<int> critic_hidden = {256, 256};  // widths, flat Q MLP
};

struct AgentConfig {
  Algorithm algorithm = Algorithm::kPerObjectTd3;
  PerObjectTd3Config td3;           // the shared TD3 settings and the SetNet shapes
  BaselineConfig baseline;
};

// What an agent does in a state: the paper's primitive (k, d, theta), or for
// ArbitraryTD3 a press-and-drag at an arbitrary table point.
struct AgentAction {
  SlideAction slide;                 // used when press is empty
  std::optional<PressAction> press;  // ArbitraryTD3
};

// One network of what acting needs, by a stable name (the weights topic's
// parts, weights_codec.h).
struct ActingNetwork {
  const char* name;
  nn::Sequential<float>* net;
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual Algorithm algorithm() const = 0;
  // The action for env's current state (precondition !env.done()); greedy
  // when `explore` is zero; exploration draws come from `rng` only. With
  // nothing slidable, a slide of object 0 (rejected: a wasted step).
  virtual AgentAction act(const SlideEnv& env, const Exploration& explore,
                          std::mt19937_64& rng) = 0;
  // A uniformly random action of the agent's own primitive for warm-up, or
  // nullopt when the trainer's random slide policy serves (every agent but
  // ArbitraryTD3).
  virtual std::optional<AgentAction> random_action(const SlideEnv& env, std::mt19937_64& rng);
  // One learner update on sampled transitions (slide or press ones).
  virtual UpdateStats update(const std::vector<Transition>& batch, std::mt19937_64& rng) = 0;
  // The same, told that the first demo_rows rows of batch came from the demo
  // buffer B_d (MixedSampler's order), for losses on demonstrations alone
  // (PerObjectTd3Config::margin_weight). Agents without one ignore it.
  virtual UpdateStats update(const std::vector<Transition>& batch, size_t demo_rows,
                             std::mt19937_64& rng) {
    (void)demo_rows;
    return update(batch, rng);
  }
  // Networks, targets, optimizer states and the update count into `dir`
  // (created); load() throws std::runtime_error / nn::WeightsError naming
  // the file when anything does not match (load into a fresh agent).
  virtual void save(const std::filesystem::path& dir) = 0;
  virtual void load(const std::filesystem::path& dir) = 0;
  virtual int64_t updates() const = 0;
  // The networks act() reads, in a fixed order: what the weights topic
  // carries from the learner to actors, the evaluator and the robot bridge
  // (targets, second critics and optimizer states stay with the learner).
  virtual std::vector<ActingNetwork> acting_networks() = 0;
  // The id of their architecture that a receiver compares with its own:
  // the algorithm, the observation's object dimension, each network's shape.
  virtual std::string acting_architecture() = 0;
};

// "NAME/v1;object_dim=D;PART=describe();..." over agent.acting_networks().
std::string describe_acting_networks(Agent& agent, int object_dim);

// Runs `load`, which may change `agent` (its load(), and anything else a
// checkpoint restores) and throw: when it throws, `agent` is put back as it
// was before (from a copy saved to a temporary directory first) and the
// exception goes on. What makes a checkpoint's load all-or-nothing.
void keep_agent_on_failure(Agent& agent, const std::function<void()>& load);

// Builds the configured agent. Throws std::invalid_argument on a bad setting.
std::unique_ptr<Agent> make_agent(const AgentConfig& config, const ObservationConfig& observation,
                                  const WorkspaceConfig& workspace, const TaskConfig& task,
                                  const PrimitiveConfig& bounds);

// Steps `env` with the action's primitive.
StepResult step_env(SlideEnv& env, const AgentAction& action);

// Greedy episodes of `agent`, one per scene, as run_episodes (rollout.h):
// scene i reset, the exploration generator seeded with first_seed + i.
EpisodeTally run_agent_episodes(SlideEnv& env, Agent& agent, const std::vector<Scene>& scenes,
                                uint64_t first_seed);
// One of them: `scene` with the generator seeded by `seed`, added to `t`.
void run_agent_episode(SlideEnv& env, Agent& agent, const Scene& scene, uint64_t seed,
                       EpisodeTally& t);

// The same episode one action at a time, for a caller with other work
// between actions (a process's heartbeat): start(), then step() until it
// returns true. Steps as run_agent_episode does, action for action.
class AgentEpisode {
 public:
  void start(SlideEnv& env, const Scene& scene, uint64_t seed);
  // One action unless the episode has ended; true once it has (it is then
  // added to `t`, once).
  bool step(SlideEnv& env, Agent& agent, EpisodeTally& t);

 private:
  std::mt19937_64 rng_;
  int slid_ = -1;
  StepResult last_;
  bool tallied_ = false;
};

}  // namespace flatslide
