// The learner's core: updates the paper's networks from replay batches,
// packs weights for the weights topic every K updates, owns Algorithm 1's
// curriculum controller (fed by the actors' episode results) and writes
// metrics and checkpoints. Plain C++: learner/src/main.cc moves its
// messages over DDS; tests call it directly. Not thread-safe.
//
// Curriculum. Episodes that started from a demonstration state are not
// reported to the controller: zeta measures the task from random starts
// (a demo start is the easier sub-task near the end). With
// zeta_from_greedy only the actors' greedy episodes are reported (see
// actor.h: exploration noise would keep zeta below beta_high). The controller's
// state is broadcast whenever mu changes, and every broadcast_every_episodes
// episodes (epsilon and delta decay per episode once mu reaches n).
//
// Metrics (<out_dir>/metrics.jsonl, JSON lines, the in-process trainer's
// types so tools/plot_metrics draws both): "episode" per episode result,
// "update" every log_every_updates updates, "eval" per evaluator report.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/curriculum.h"
#include "flatslide/agent.h"
#include "flatslide/protocol.h"
#include "flatslide/replay_config.h"

namespace flatslide {

struct LearnerConfig {
  uint32_t id = 0;                       // names its reply topic
  int batch_size = 128;                  // transitions per update
  int publish_every_updates = 50;        // K: weights published every K updates
  int64_t checkpoint_every_updates = 5000;  // 0: only on stop
  int64_t max_updates = 0;               // 0: until stopped
  bool curriculum = true;                // Algorithm 1 on (the ablation switch)
  bool zeta_from_greedy = true;          // only greedy episodes measure zeta
  int broadcast_every_episodes = 10;     // curriculum broadcasts at least this often
  int64_t log_every_updates = 200;       // "update" metric lines
};

// Empty when valid, else a sentence naming the bad field.
std::string validate(const LearnerConfig& config);

// (The agent itself comes built: any Agent, make_agent() in the programs.)
struct LearnerModel {
  CurriculumConfig curriculum;
};

struct LearnerCounters {
  int64_t updates = 0;
  int64_t episodes = 0;            // results received
  int64_t env_steps = 0;           // actions of those episodes
  uint64_t weights_version = 0;    // last packed
  uint64_t curriculum_version = 0; // last broadcast
  int64_t rejected_batches = 0;    // replies whose transitions failed validation
  // Optimiser steps skipped for a non-finite gradient since this process
  // started (not checkpointed: a resumed learner counts afresh).
  int64_t skipped_steps = 0;
};

class LearnerCore {
 public:
  // Creates out_dir; metrics.jsonl is appended to (a resumed run continues
  // its file). Throws std::invalid_argument naming a bad field.
  // Updates `agent` (any Agent) and publishes its acting networks.
  LearnerCore(const AppConfig& app, const LearnerConfig& config, const LearnerModel& model,
              std::unique_ptr<Agent> agent, const std::filesystem::path& out_dir);
  ~LearnerCore();

  // One update from a replay batch whose first demo_rows rows came from B_d
  // (SampleReply::demo_count).
  UpdateStats train(const std::vector<Transition>& batch, size_t demo_rows);
  bool weights_due() const;
  // The next weights packet (version + 1).
  protocol::WeightsPacket next_weights();

  void on_episode(const protocol::EpisodeResult& result);
  void on_eval(const protocol::EvalReport& report);
  bool curriculum_due() const;
  protocol::CurriculumBroadcast next_curriculum();
  bool checkpoint_due() const;
  bool done() const;  // max_updates reached

  // Checkpoint directory: agent/ (networks, targets, optimizers),
  // learner.txt (counters, update RNG, curriculum state). Written to
  // dir.tmp, fsynced and renamed over dir (write_directory_atomically).
  void save(const std::filesystem::path& dir);
  // Loads a checkpoint written by save() (falls back to dir.old after a
  // crash between the renames); throws std::runtime_error / WeightsError
  // naming the file.
  void load(const std::filesystem::path& dir);

  const LearnerCounters& counters() const;
  int curriculum_mu() const;
  // Success rate of the last 100 episode results with `objects` objects
  // (-1 when none), for the progress line.
  double recent_success(int objects) const;
  const UpdateStats& last_update() const;
  Agent& agent();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flatslide
