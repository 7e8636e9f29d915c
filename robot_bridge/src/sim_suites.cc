#include "flatslide/sim_suites.h"

#include <algorithm>
#include <cstdio>

#include "flatslide/app_config.h"
#include "flatslide/scene_file.h"

namespace flatslide {

std::string SuiteTally::line() const {
  char b[160];
  std::snprintf(b, sizeof b, "%s: %d episodes, success %.1f%%, actions %.2f;", suite.c_str(), episodes,
                episodes ? 100.0 * successes / episodes : 0.0, episodes ? double(actions) / episodes : 0.0);
  std::string out = b;
  for (const auto& [end, count] : ends) out += " " + end + " " + std::to_string(count);
  return out;
}

std::string SuiteTally::json() const {
  char success[32], mean[32];
  std::snprintf(success, sizeof success, "%.1f", episodes ? 100.0 * successes / episodes : 0.0);
  std::snprintf(mean, sizeof mean, "%.2f", episodes ? double(actions) / episodes : 0.0);
  std::string out = "\"success_" + suite + "\": " + success + ", \"actions_" + suite + "\": " + mean +
                    ", \"ends_" + suite + "\": {";
  const char* comma = "";
  for (const auto& [end, count] : ends) {
    out += comma + ("\"" + end + "\": ") + std::to_string(count);
    comma = ", ";
  }
  return out + "}";
}

std::vector<SuiteTally> run_sim_suites(SimLab& lab, const Actor& act, const BridgeSetup& setup, const SuiteRun& run,
                                       BridgeLog& log) {
  SlideEnv twin(setup.env);
  std::vector<SuiteTally> out;
  for (const std::string& suite : run.suites) {
    const Suite s = load_suite_file(repository_root() + "/deploy/suites/" + suite + ".yaml");
    const int n = std::min<int>(run.episodes, static_cast<int>(s.scenes.size()));
    SuiteTally t;
    t.suite = suite;
    for (int i = 0; i < n && !(setup.stop && setup.stop()); ++i) {
      const std::string name = suite + "_" + std::to_string(i);
      if (run.before_episode) run.before_episode();
      if (!lab.ready()) {
        if (run.say) run.say("the watchdog was latched; the lab's operator resets it for " + name);
        lab.reset_watchdog();
      }
      const ObjectCatalogue& c = lab.reset(s.scenes[i]);
      const EpisodeReport r = run_bridge_episode(lab, lab, act, twin, c, setup, name, &log);
      log.episode(name, r);
      if (run.after_episode) run.after_episode(r);
      ++t.episodes;
      t.successes += r.success;
      t.actions += r.actions;
      ++t.ends[r.end];
    }
    if (run.say) run.say(t.line());
    out.push_back(t);
  }
  return out;
}

}  // namespace flatslide
