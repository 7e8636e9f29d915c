// Episodes of evaluation suites in the simulated lab: each suite's first
// scenes, one bridge episode each, tallied as the evaluator tallies its own.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flatslide/bridge_episode.h"
#include "flatslide/bridge_log.h"
#include "flatslide/sim_lab.h"

namespace flatslide {

struct SuiteTally {
  std::string suite;
  int episodes = 0, successes = 0, actions = 0;
  std::map<std::string, int> ends;  // EpisodeReport::end -> episodes
  // "r3: 20 episodes, success 100.0%, actions 1.40; success 20"
  std::string line() const;
  // "\"success_r3\": 100.0, \"actions_r3\": 1.40, \"ends_r3\": {\"success\": 20}"
  std::string json() const;
};

struct SuiteRun {
  std::vector<std::string> suites;   // deploy/suites/<name>.yaml
  int episodes = 20;                 // per suite, its first scenes
  std::function<void()> before_episode;  // e.g. take the newest live weights
  std::function<void(const EpisodeReport&)> after_episode;  // e.g. count it for a heartbeat
  std::function<void(const std::string&)> say;  // a log line
};

// Stops early when setup.stop() says so; a watchdog the last episode
// latched is reset first (the lab's operator), and said.
std::vector<SuiteTally> run_sim_suites(SimLab& lab, const Actor& act, const BridgeSetup& setup, const SuiteRun& run,
                                       BridgeLog& log);

}  // namespace flatslide
