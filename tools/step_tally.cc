// step_tally: what the steps of a policy's episodes did, by how the episodes
// ended (the step limit above all): drags the guards clipped, short drags,
// steps without progress, the same object slid again without progress,
// graspable targets slid again, obstacles slid twice, the scripted expert's
// acts (the look-ahead's lookahead_expert candidate). See --help.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/cli.h"
#include "flatslide/expert.h"
#include "flatslide/scene_file.h"
#include "flatslide/step_tally.h"
#include "flatslide/train_settings.h"
#include "flatslide/weights_codec.h"
#include "flatslide/weights_file.h"

namespace flatslide {
namespace {

struct Args {
  std::string config;
  std::string checkpoint;  // "" = the scripted expert
  std::string weights;     // a weights file (weights_file.h) instead of a checkpoint
  std::string train_config;
  std::vector<std::string> suites = {"r9", "c9"};
  int episodes = 0;        // per suite, 0 = all
  double short_mm = 1000 * StepTallyConfig{}.short_m;
  double progress_mm = 1000 * StepTallyConfig{}.progress_m;
};

constexpr const char* kDescription =
    "Greedy episodes of a trained agent (RUN/checkpoint, with the run's train.yaml or\n"
    "--train-config; or --weights FILE, with --train-config or deploy/config/train.yaml)\n"
    "or of the scripted expert (neither) on the suites\n"
    "deploy/suites/<name>.yaml. For the episodes of each end (step_limit, success,\n"
    "fell) it counts steps: rejected, clipped by a guard (table or shove), clipped by\n"
    "reach, short drags, without progress (no target became graspable and the\n"
    "targets' summed goal distance fell by less than --progress-mm), the previous\n"
    "step's object again without progress, a graspable target slid, an obstacle\n"
    "slid again, the slide the scripted expert's act at the state (to 1 mm and 1 mrad:\n"
    "the look-ahead's agent.lookahead_expert candidate won). One line per suite and\n"
    "end, and a last JSON line.";

void declare(cli::Parser& p, Args& a) {
  p.option("--checkpoint", a.checkpoint, "RUN/checkpoint", "the agent; none: the scripted expert");
  p.option("--weights", a.weights, "FILE", "the agent's acting networks instead (models/)");
  p.option("--train-config", a.train_config, "FILE", "the agent's settings")
      .shows_default("RUN/train.yaml");
  p.option("--suites", a.suites, "r9,c9,...", "suite names");
  p.option("--episodes", a.episodes, "N", "scenes per suite, 0 = all").min(0);
  p.option("--short-mm", a.short_mm, "MM", "a drag shorter is short").min(0);
  p.option("--progress-mm", a.progress_mm, "MM", "least progress of the targets").min(0);
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
}

// Whether `slide` is the scripted expert's act at env's state, as the
// look-ahead's expert candidate computes it (a fresh expert): to 1 mm and
// 1 mrad, since the agent's action units round it; a proposal of the
// networks' own lands this close by chance alone.
bool is_expert_act(const SlideEnv& env, const SlideAction& slide) {
  ScriptedExpert fresh;
  fresh.begin_episode(env, 0);
  const SlideAction e = fresh.act(env);
  return e.object == slide.object && std::abs(e.distance - slide.distance) < 1e-3 &&
         std::abs(std::remainder(e.angle - slide.angle, 2 * M_PI)) < 1e-3;
}

// One greedy episode of `agent` (or the expert when null) from `scene`.
void run_episode(SlideEnv& env, Agent* agent, ScriptedExpert& expert, const Scene& scene,
                 uint64_t seed, StepTallier& tallier) {
  env.reset(scene);
  std::mt19937_64 rng(seed);
  if (!agent) expert.begin_episode(env, seed);
  tallier.begin(env.status());
  while (!env.done()) {
    const AgentAction a = agent ? agent->act(env, Exploration{}, rng)
                                : AgentAction{expert.act(env), std::nullopt};
    const bool expert_act = !agent || (!a.press && is_expert_act(env, a.slide));
    const StepResult r = step_env(env, a);
    tallier.observe(a.press ? -1 : a.slide.object, r, expert_act);
  }
  tallier.end(env.end());
}

std::string counts_json(const std::string& key, const StepCounts& c) {
  const std::pair<const char*, int64_t> fields[] = {
      {"episodes", c.episodes},
      {"steps", c.steps},
      {"rejected", c.rejected},
      {"guard_clipped", c.guard_clipped},
      {"reach_clipped", c.reach_clipped},
      {"short", c.short_drags},
      {"no_progress", c.no_progress},
      {"repeat_no_progress", c.repeat_no_progress},
      {"graspable_target", c.graspable_target},
      {"obstacle_again", c.obstacle_again},
      {"expert_act", c.expert_act}};
  std::string out;
  for (const auto& [name, value] : fields) {
    out += ", \"" + key + "_" + name + "\": " + std::to_string(value);
  }
  return out;
}

void print_counts(const std::string& key, const StepCounts& c) {
  const double n = c.steps > 0 ? double(c.steps) : 1;
  std::printf(
      "%s: %lld episodes, %lld steps (%.2f per episode); of the steps %% rejected %.1f, "
      "guard-clipped %.1f, reach-clipped %.1f, short %.1f, no progress %.1f, same object "
      "again without progress %.1f, graspable target slid %.1f, obstacle slid again %.1f, "
      "the expert's act %.1f\n",
      key.c_str(), (long long)c.episodes, (long long)c.steps,
      c.episodes > 0 ? double(c.steps) / double(c.episodes) : 0.0, 100 * c.rejected / n,
      100 * c.guard_clipped / n, 100 * c.reach_clipped / n, 100 * c.short_drags / n,
      100 * c.no_progress / n, 100 * c.repeat_no_progress / n, 100 * c.graspable_target / n,
      100 * c.obstacle_again / n, 100 * c.expert_act / n);
}

// The agent of --checkpoint or --weights; null: the scripted expert.
std::unique_ptr<Agent> load_agent(const Args& a, const AppConfig& app) {
  if (!a.weights.empty() && !a.checkpoint.empty()) {
    throw std::invalid_argument("--weights and --checkpoint: give one of them");
  }
  if (a.weights.empty() && a.checkpoint.empty()) return nullptr;
  const TrainSettings s =
      a.weights.empty()
          ? load_checkpoint_train_settings(a.checkpoint, a.train_config, "step_tally")
          : load_train_settings(a.train_config.empty() ? default_train_settings_path()
                                                       : a.train_config);
  std::unique_ptr<Agent> agent =
      make_agent(s.agent_config(), s.observation, app.sim.workspace, app.task, app.sim.primitive);
  if (a.weights.empty()) {
    agent->load(std::filesystem::path(a.checkpoint) / "agent");
  } else {
    unpack_weights(load_weights_file(a.weights), *agent);
  }
  return agent;
}

int run(const Args& a) {
  const StepTallyConfig tally{a.short_mm / 1000, a.progress_mm / 1000};
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  const std::unique_ptr<Agent> agent = load_agent(a, app);
  ScriptedExpert expert;
  SlideEnv env({app.sim, app.task, app.reward});
  std::string json = std::string("{\"policy\": \"") + (agent ? "agent" : "expert") + "\"";
  for (const std::string& name : a.suites) {
    const Suite suite = load_suite_file(repository_root() + "/deploy/suites/" + name + ".yaml");
    const size_t n = a.episodes > 0 ? std::min(suite.scenes.size(), size_t(a.episodes))
                                    : suite.scenes.size();
    StepTallier tallier(tally);
    for (size_t i = 0; i < n; ++i) {
      run_episode(env, agent.get(), expert, suite.scenes[i], app.seed + i, tallier);
    }
    for (EpisodeEnd end : {EpisodeEnd::kStepLimit, EpisodeEnd::kSuccess, EpisodeEnd::kFell}) {
      const std::string key = name + "_" + std::string(episode_end_name(end));
      print_counts(key, tallier.tally().of(end));
      json += counts_json(key, tallier.tally().of(end));
    }
  }
  std::printf("%s}\n", json.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  flatslide::Args a;
  flatslide::cli::Parser p("step_tally", flatslide::kDescription);
  flatslide::declare(p, a);
  return flatslide::cli::run_main(p, argc, argv, [&] { return flatslide::run(a); });
}
