// An actor of the distributed system: runs episodes of the sliding task and
// turns them into transition batches and episode results. Plain C++: the
// process main (actor/src/main.cc) moves these over DDS, tests call it
// directly. Single-threaded, not thread-safe.
//
// Episodes. With the curriculum (Algorithm 1) each episode's object and
// target counts, whether it starts from a demonstration state, and the
// exploration (epsilon, delta) come from the learner's latest curriculum
// broadcast; this actor draws n_i itself from the broadcast mu with its own
// generator (seed + id). Without it, ActorConfig's objects/targets/explore.
// Zeta, the success rate that moves mu, is measured on greedy episodes:
// with the exploration of Algorithm 1 (epsilon 0.3, delta 0.2 action units,
// i.e. 36 degrees of noise on theta) training episodes stayed below
// beta_high at 2 objects for the first hour of the full run while greedy
// evaluation on r3 reached 85%, and exploration only decays once mu = n:
// measured on noisy episodes, mu would never rise.
// Until the first weights arrive the actor acts with the uniform random
// policy (the warm-up of the in-process trainer); afterwards with the
// latest weights, also when the learner goes silent (it says so in
// status_note()).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "flatslide/app_config.h"
#include "flatslide/curriculum.h"
#include "flatslide/agent.h"
#include "flatslide/protocol.h"
#include "flatslide/replay_config.h"

namespace flatslide {

struct ActorConfig {
  uint32_t id = 0;                     // actor i seeds from AppConfig::seed + i
  int publish_every_transitions = 8;  // a batch leaves when this full or at an episode end (cluster.yaml says why 8)
  bool curriculum = true;              // Algorithm 1 decides the episodes
  int objects = 9;                     // without the curriculum: objects per scene
  int targets = 3;                     //   and targets
  Exploration explore{0.1, 0.1};       //   and exploration (epsilon, delta action units)
  bool demo_starts = true;             // honour the curriculum's demo-state starts
  int demo_max_back = 3;               // actions: demo starts at most this far before the end
  // With the curriculum: every greedy_every-th episode (once weights
  // arrived, not a demo start) acts without exploration noise and is
  // flagged greedy; the learner measures zeta on those (0: none).
  int greedy_every = 4;
  // Act with agent.lookahead (act_lookahead.h) too. Off: the look-ahead
  // simulates lookahead slides per step, so it divides an actor's
  // transitions per second several times over and the replay's ratio slows
  // the learner with them; the evaluator and the bridge use it regardless.
  bool lookahead = false;
};

// Empty when valid, else a sentence naming the bad field.
std::string validate(const ActorConfig& config);

// What the actor needs of the learner's configuration to act and record.
// (The agent itself comes built: any Agent, make_agent() in the programs.)
struct ActorModel {
  ReplayConfig replay;        // n_step and gamma of the recorded transitions
  CurriculumConfig curriculum;
};

class ActorCore {
 public:
  // Throws std::invalid_argument naming a bad config field.
  // `agent` acts once weights arrived (set_weights loads its acting
  // networks); it is never updated here.
  ActorCore(const AppConfig& app, const ActorConfig& config, const ActorModel& model,
            std::unique_ptr<Agent> agent, uint64_t incarnation);
  ~ActorCore();

  // One environment action; starts the next episode first when needed. An
  // episode that starts on a demonstration state first takes one call per
  // action of the expert's run to it (expert_steps), so a caller between
  // calls (the heartbeat) is never held up for a whole expert episode.
  void step();

  // Loads a weights packet. On a bad or mismatched packet returns false,
  // keeps acting on the previous weights and sets *error to the reason.
  bool set_weights(const protocol::WeightsPacket& packet, std::string* error);
  // Adopts a curriculum broadcast (mu, targets, exploration, zeta, the
  // learner's episode count for M_0). On a broadcast that does not fit this
  // actor's curriculum config returns false and sets *error.
  bool set_curriculum(const protocol::CurriculumBroadcast& broadcast, std::string* error);

  // A batch ready to publish (publish_every_transitions, or at an episode
  // end); sequence numbers count up from 0. Returns false when none is.
  bool take_batch(protocol::TransitionBatch& out);
  // The next finished episode's result.
  bool take_episode(protocol::EpisodeResult& out);

  uint64_t weights_version() const;
  uint64_t curriculum_version() const;
  int64_t env_steps() const;
  int64_t episodes() const;
  int64_t demo_starts() const;
  int64_t expert_steps() const;  // expert actions of the demonstration-state starts

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flatslide
