// Algorithm names, the agent factory, the PerObjectTd3Learner adapter's act (agent.h,
// per_object_td3_learner.h).
#include "flatslide/agent.h"

#include <array>
#include <atomic>
#include <unistd.h>
#include <stdexcept>

#include "flatslide/act_lookahead.h"
#include "flatslide/arbitrary_td3_agent.h"
#include "flatslide/per_object_td3_learner.h"
#include "flatslide/pdqn_agent.h"
#include "flatslide/qtd3_agent.h"

namespace flatslide {

namespace {
constexpr std::array<std::string_view, 5> kNames = {"ours", "pdqn", "mpdqn", "qtd3",
                                                    "arbitrary_td3"};
}  // namespace

std::string_view algorithm_name(Algorithm a) { return kNames.at(static_cast<size_t>(a)); }

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Algorithm>(i);
  }
  return std::nullopt;
}

std::optional<AgentAction> Agent::random_action(const SlideEnv&, std::mt19937_64&) {
  return std::nullopt;
}

void keep_agent_on_failure(Agent& agent, const std::function<void()>& load) {
  static std::atomic<int> serial{0};
  const std::filesystem::path backup =
      std::filesystem::temp_directory_path() /
      ("flatslide_agent_backup_" + std::to_string(::getpid()) + "_" + std::to_string(serial++));
  std::filesystem::remove_all(backup);
  agent.save(backup);
  try {
    load();
  } catch (...) {
    agent.load(backup);
    std::filesystem::remove_all(backup);
    throw;
  }
  std::filesystem::remove_all(backup);
}

std::unique_ptr<Agent> make_agent(const AgentConfig& c, const ObservationConfig& observation,
                                  const WorkspaceConfig& workspace, const TaskConfig& task,
                                  const PrimitiveConfig& bounds) {
  switch (c.algorithm) {
    case Algorithm::kPerObjectTd3:
      return std::make_unique<PerObjectTd3Learner>(c.td3, observation, workspace, task, bounds);
    case Algorithm::kPdqn:
    case Algorithm::kMpdqn:
      return std::make_unique<PdqnAgent>(c, observation, workspace, task, bounds,
                                         c.algorithm == Algorithm::kMpdqn);
    case Algorithm::kQtd3:
      return std::make_unique<QTd3Agent>(c, observation, workspace, task, bounds);
    case Algorithm::kArbitraryTd3:
      return std::make_unique<ArbitraryTd3Agent>(c, observation, workspace, task, bounds);
  }
  throw std::invalid_argument("unknown algorithm");
}

std::string describe_acting_networks(Agent& agent, int object_dim) {
  std::string out = std::string(algorithm_name(agent.algorithm())) +
                    "/v1;object_dim=" + std::to_string(object_dim);
  for (const ActingNetwork& n : agent.acting_networks()) {
    out += std::string(";") + n.name + "=" + n.net->describe();
  }
  return out;
}

StepResult step_env(SlideEnv& env, const AgentAction& action) {
  return action.press ? env.step(*action.press) : env.step(action.slide);
}

EpisodeTally run_agent_episodes(SlideEnv& env, Agent& agent, const std::vector<Scene>& scenes,
                                uint64_t first_seed) {
  EpisodeTally t;
  for (size_t i = 0; i < scenes.size(); ++i) {
    run_agent_episode(env, agent, scenes[i], first_seed + i, t);
  }
  return t;
}

void run_agent_episode(SlideEnv& env, Agent& agent, const Scene& scene, uint64_t seed,
                       EpisodeTally& t) {
  AgentEpisode episode;
  episode.start(env, scene, seed);
  while (!episode.step(env, agent, t)) {
  }
}

void AgentEpisode::start(SlideEnv& env, const Scene& scene, uint64_t seed) {
  env.reset(scene);
  rng_.seed(seed);
  slid_ = -1;
  last_ = StepResult{};
  tallied_ = false;
}

bool AgentEpisode::step(SlideEnv& env, Agent& agent, EpisodeTally& t) {
  if (tallied_) return true;
  if (!env.done()) {
    const AgentAction action = agent.act(env, Exploration{}, rng_);
    slid_ = action.press ? -1 : action.slide.object;
    last_ = step_env(env, action);
  }
  if (!env.done()) return false;
  tally_episode(t, env, slid_, last_);
  tallied_ = true;
  return true;
}

AgentAction PerObjectTd3Learner::act(const SlideEnv& env, const Exploration& explore,
                             std::mt19937_64& rng) {
  const ActionChoice c = choose_action(agent_, obs_, env, explore, rng, columns_);
  AgentAction out;
  if (c.object >= 0) out.slide = agent_.to_slide(c);
  return out;
}

}  // namespace flatslide
