// The in-process trainer: environment, replay and learner in one process,
// from the same components the distributed system uses (no transport here).
//
// Loop: every env step inserts its transitions into the train buffer and,
// once the buffer holds `warmup_steps` transitions, owes `updates_per_step`
// learner updates (fractions carry over). The first warmup_steps actions come from the
// uniform random policy; then the agent acts with exploration decaying
// linearly from explore_start to explore_end over explore_decay_steps.
// With demo_episodes > 0 the scripted expert first fills the demo buffer and
// every batch mixes it in (MixedSampler).
// Writes JSON lines to <out_dir>/metrics.jsonl: "episode" (each episode),
// "update" (every log_every updates: losses, Q statistics, updates/s) and
// "eval" (greedy success on a fixed, seeded scene set). A progress line goes
// to stderr.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/curriculum.h"
#include "flatslide/per_object_td3_agent.h"
#include "flatslide/observation.h"
#include "flatslide/replay_config.h"

namespace flatslide {

struct TrainerConfig {
  int64_t env_steps = 200000;        // environment steps (actions); the last episode is finished
  // Wall-clock budget of this process, minutes: training stops at the first
  // episode end past it (then the final checkpoint and evaluations, which
  // are not counted). 0: no limit, env_steps alone ends the run.
  double wall_minutes = 55;
  int objects = 3;                   // objects per training scene
  int targets = 1;                   // of which targets
  int64_t warmup_steps = 500;        // random actions before learning starts
  int batch_size = 128;              // transitions per update
  double updates_per_step = 1.0;     // learner updates per env step
  Exploration explore_start{0.3, 0.2};
  Exploration explore_end{0.05, 0.1};
  int64_t explore_decay_steps = 10000;
  int64_t eval_every_steps = 5000;   // 0: no periodic evaluation
  int eval_episodes = 50;            // scenes per evaluation (fixed seeds)
  int64_t log_every_updates = 200;
  // Scripted-expert episodes recorded into the demo buffer B_d before
  // training (Algorithm 1 line 4); batches then draw ReplayConfig::
  // demo_fraction from it. 0: no demonstrations.
  int demo_episodes = 3000;
  // A suite file (deploy/suites/r3.yaml, ...) the final evaluation also runs
  // on, every scene of it; "" for none.
  std::string eval_suite = "deploy/suites/r3.yaml";
  // Checkpoint into <out_dir>/checkpoint every this many env steps (at the
  // next episode end) and at the end; 0: only at the end. A checkpoint holds
  // the agent (networks, targets, optimizers), both replay buffers (contents,
  // counters, sampling RNGs), the batch mix carry, the trainer's counters and
  // RNG: a resumed run continues exactly as the uninterrupted one would.
  // Written to checkpoint.tmp, fsynced, then swapped in (checkpoint.old is
  // kept until the swap is done, and used when checkpoint is missing):
  // write_directory_atomically.
  int64_t checkpoint_every_steps = 5000;
  bool resume = false;               // continue from <out_dir>/checkpoint
  // Algorithm 1's curriculum (common/curriculum): each episode's object and
  // target counts and the exploration (epsilon, delta) come from the
  // controller instead of objects/targets and explore_*; its state is part
  // of the checkpoint. With the controller's demo_start, an episode starts
  // from a state on the expert's demonstration of its scene (demo_start.h);
  // such episodes are not reported to the controller. With demo_episodes,
  // the demonstrations are spread over min_objects ... max_objects.
  bool curriculum = false;
  // Without the curriculum: episodes still start from demonstration states
  // with Algorithm 1's p_d = clip(1 - zeta / demo_alpha, eps_1, eps_2)
  // (curriculum_config's demo_* keys), zeta over the latest window of
  // random-start episodes; objects, targets and exploration stay the
  // trainer's own. The object count never changes.
  bool demo_starts = true;
  CurriculumConfig curriculum_config;
  std::string out_dir = "runs/latest";
  bool progress = true;              // the stderr progress line
};

struct EvalResult {
  int episodes = 0;
  double success_rate = 0;           // fraction
  double mean_actions = 0;           // over all episodes
  int falls = 0;
};

// The weights of the run's best periodic evaluation (TrainerConfig::
// eval_every_steps, and the final one), kept in <out_dir>/best/agent; ties
// keep the earlier weights. env_steps -1: no evaluation ran.
struct BestResult {
  int64_t env_steps = -1;           // when they were evaluated
  double eval_success_rate = 0;     // on the trainer's evaluation scenes (fraction)
  std::optional<EvalResult> suite;  // on eval_suite, when one is set
};

class InProcessTrainer {
 public:
  // The paper's method.
  InProcessTrainer(const AppConfig& app, const TrainerConfig& trainer, const PerObjectTd3Config& agent,
                   const ObservationConfig& observation, const ReplayConfig& replay);
  // Any algorithm (agent.h). Throws std::invalid_argument when a scene can
  // have more objects than a flat baseline's max_objects.
  InProcessTrainer(const AppConfig& app, const TrainerConfig& trainer, const AgentConfig& agent,
                   const ObservationConfig& observation, const ReplayConfig& replay);
  ~InProcessTrainer();
  // Runs to env_steps; returns the last evaluation (of eval_suite when set).
  EvalResult run();
  // After run(): the best weights' figures.
  BestResult best() const;
  // Greedy evaluation on `episodes` scenes of `objects`/`targets` from
  // seeds derived from `seed` (the same scenes every call).
  EvalResult evaluate(int episodes, int objects, int targets, uint64_t seed);
  // Greedy evaluation on every scene of a suite file.
  EvalResult evaluate_suite(const std::string& path);
  // The paper's agent; throws std::logic_error when another algorithm runs.
  PerObjectTd3Agent& agent();
  // The agent of whichever algorithm runs.
  Agent& learner();
  // Writes a checkpoint now (see TrainerConfig::checkpoint_every_steps).
  void save_checkpoint();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flatslide
