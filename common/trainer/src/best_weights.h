// The agent weights of a run's best periodic evaluation (internal to the
// trainer): <out>/best/agent (Agent::save) and <out>/best/eval.txt
// ("env_steps N", "success_rate X", the 50-scene evaluation that chose them).
// The periodic evaluation scenes are the trainer's own seeded set, not a
// suite file, so a suite scored with these weights is not the set that
// selected them. Written to best.tmp, fsynced and swapped in, as checkpoints
// (write_directory_atomically).
#pragma once

#include <cstdint>
#include <filesystem>

#include "flatslide/agent.h"

namespace flatslide {

class BestWeights {
 public:
  // resume: reads <out_dir>/best/eval.txt when it exists (a resumed run
  // keeps its best); otherwise removes <out_dir>/best, an earlier run's.
  BestWeights(const std::filesystem::path& out_dir, bool resume);
  // Saves `agent` when `success_rate` beats every earlier offer (ties keep
  // the earlier weights). Returns whether it saved.
  bool offer(Agent& agent, double success_rate, int64_t env_steps);
  bool exists() const { return env_steps_ >= 0; }
  double success_rate() const { return success_rate_; }
  int64_t env_steps() const { return env_steps_; }  // -1 until the first offer
  std::filesystem::path agent_dir() const;  // best.old/agent after a crash in the swap

 private:
  std::filesystem::path dir_;
  double success_rate_ = -1;
  int64_t env_steps_ = -1;
};

}  // namespace flatslide
