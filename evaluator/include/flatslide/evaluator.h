// The evaluator's core: scores the live policy (the weights topic's latest
// packet) greedily on fixed scene suites, every `every_versions` weight
// versions (E, 2E, ...: version 1 is the untrained initialisation), one
// episode per call so the process keeps its heartbeat while it works (a
// nine-object episode with the look-ahead takes a second or two; a suite,
// tens of seconds).
// Plain C++: evaluator/src/main.cc moves its messages over DDS; tests call
// it directly. Not thread-safe.
//
// Results also go to <out_dir>/evals.jsonl, one line per suite run with the
// weight version they belong to.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/agent.h"
#include "flatslide/protocol.h"

namespace flatslide {

struct EvaluatorConfig {
  int every_versions = 100;            // E: evaluate weight versions E, 2E, 3E, ...
  std::vector<std::string> suites = {"r3", "r6", "r9", "c3", "c6", "c9"};  // names in suites_dir
  std::string suites_dir = "deploy/suites";  // relative to the repository root unless absolute
  int episodes_per_suite = 20;         // the suite's first scenes (0: every scene)
  // true: acts as train.yaml's agent says (the default act: 9 candidates in
  // estimated actions with the 5-step rollout). Off: by value over at most 3
  // candidates, one slide each; the default act costs about 16 times as much
  // per act (deploy/bench.sh learner), so a six-suite round (14 minutes
  // beside training) would take hours and the learning curve would get few
  // points; tools/evaluate and the bridge act with all of train.yaml.
  bool rollout = false;
};

std::string validate(const EvaluatorConfig& config);

class EvaluatorCore {
 public:
  // Loads the suites now: throws ConfigError naming a missing or bad file.
  // `agent` (any Agent) acts greedily with each round's weights.
  EvaluatorCore(const AppConfig& app, const EvaluatorConfig& config, std::unique_ptr<Agent> agent,
                const std::filesystem::path& out_dir);
  ~EvaluatorCore();

  // Offers the latest packet. Returns false with *error on a bad packet.
  // A version due for evaluation (see every_versions) starts a round over
  // every suite. One arriving mid-round waits for the round to end (only
  // the newest such packet is kept): a slow evaluator skips versions
  // rather than never finishing a round.
  bool offer(const protocol::WeightsPacket& packet, std::string* error);
  // Runs the next action of the current round's episode (one call per
  // action, so the process's heartbeat keeps beating through a long
  // episode); the suite's report when that action ends a suite, nothing
  // otherwise (and nothing when idle). Scene i of a suite is seeded as
  // run_agent_episodes seeds it, and its figures are the same.
  std::optional<protocol::EvalReport> run_next();
  bool busy() const;
  uint64_t last_evaluated_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flatslide
