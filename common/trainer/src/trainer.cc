#include "flatslide/trainer.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "flatslide/atomic_dir.h"
#include "flatslide/per_object_td3_learner.h"
#include "flatslide/demo_start.h"
#include "flatslide/expert.h"
#include "flatslide/mixed_sampler.h"
#include "flatslide/random_policy.h"
#include "flatslide/recorder.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/rollout.h"
#include "flatslide/scenegen.h"
#include "flatslide/scene_file.h"
#include "best_weights.h"
#include "flatslide/metrics_writer.h"

namespace flatslide {

namespace {
using Clock = std::chrono::steady_clock;

// Demo-state starts without the curriculum: the controller held at the run's
// object count (mu never moves), consulted only for p_d, whose zeta is then
// the success rate of the latest window of random-start episodes.
CurriculumConfig fixed_count_controller(CurriculumConfig c, int objects) {
  c.min_objects = c.max_objects = std::max(2, objects);
  return c;
}
constexpr uint64_t kEvalSeedSalt = 0xE7A1'5EED'0000'0001ull;

ReplayConfig trainer_replay(ReplayConfig r, const TrainerConfig& t) {
  r.samples_per_insert = 0;  // the trainer paces updates itself
  r.min_size_to_sample =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max<int64_t>(1, t.warmup_steps)), 1,
                              r.capacity_transitions);
  return r;
}

// A flat baseline's slots must hold every scene the run can draw.
void check_slots(const AgentConfig& a, const TrainerConfig& t) {
  const bool flat = a.algorithm == Algorithm::kPdqn || a.algorithm == Algorithm::kMpdqn ||
                    a.algorithm == Algorithm::kArbitraryTd3;
  const int most = t.curriculum ? t.curriculum_config.max_objects : t.objects;
  if (flat && most > a.baseline.max_objects) {
    throw std::invalid_argument(std::string(algorithm_name(a.algorithm)) + ": scenes of " +
                                std::to_string(most) + " objects do not fit max_objects " +
                                std::to_string(a.baseline.max_objects));
  }
}

Exploration lerp(const Exploration& a, const Exploration& b, double f) {
  f = std::clamp(f, 0.0, 1.0);
  return {a.epsilon + f * (b.epsilon - a.epsilon), a.delta + f * (b.delta - a.delta)};
}
}  // namespace

struct InProcessTrainer::Impl {
  AppConfig app;
  TrainerConfig tc;
  EnvConfig env_cfg;
  SlideEnv env, eval_env;
  std::unique_ptr<Agent> agent;
  ReplayBuffer buffer;
  ReplayBuffer demo;
  MixedSampler sampler;
  EpisodeRecorder recorder;
  int recorder_n_step;
  double recorder_gamma;
  RandomPolicy random_policy;
  // Exploration draws of the episode being run, reseeded at each episode
  // start (so checkpoints, at episode ends, need not hold it).
  std::mt19937_64 episode_rng;
  std::mt19937_64 update_rng;
  MetricsWriter metrics;
  std::vector<Transition> sample;
  int64_t env_steps = 0, episodes = 0, updates = 0, rejected_transitions = 0;
  int64_t skipped_steps = 0;  // since this process started (not checkpointed)
  double updates_due = 0;
  std::deque<bool> recent;  // last 100 episode outcomes
  UpdateStats last;
  EvalResult last_eval;
  Clock::time_point start = Clock::now(), last_progress = start;
  AgentConfig agent_config;        // to build an agent for the best weights
  ObservationConfig observation;
  BestWeights best;
  BestResult best_result;

  Impl(const AppConfig& a, const TrainerConfig& t, const AgentConfig& ac,
       const ObservationConfig& ob, const ReplayConfig& rc)
      : app(a), tc(t), env_cfg{a.sim, a.task, a.reward}, env(env_cfg), eval_env(env_cfg),
        agent(make_agent(ac, ob, a.sim.workspace, a.task, a.sim.primitive)),
        buffer(train_buffer_options(trainer_replay(rc, t))),
        demo(demo_buffer_options(trainer_replay(rc, t))),
        sampler(buffer, demo, t.demo_episodes > 0 ? rc.demo_fraction : 0.0),
        recorder(rc.n_step, rc.gamma), recorder_n_step(rc.n_step), recorder_gamma(rc.gamma),
        random_policy(a.seed), update_rng(a.seed + 7),
        metrics(t.out_dir + "/metrics.jsonl", /*append=*/t.resume),
        agent_config(ac), observation(ob), best(t.out_dir, t.resume) {
    check_slots(ac, t);
    if (t.curriculum) {
      curriculum.emplace(t.curriculum_config, a.seed + 11);
    } else if (t.demo_starts) {
      curriculum.emplace(fixed_count_controller(t.curriculum_config, t.objects), a.seed + 11);
    }
  }

  std::optional<CurriculumController> curriculum;
  EpisodePlan plan;  // this episode's object and target counts
  bool demo_start = false;  // this episode started from a demonstration state
  ScriptedExpert start_expert;  // runs the demonstrations of demo-state starts

  // Resets `env` for the next episode: a random scene, or with the
  // curriculum's demo_start a state on the expert's demonstration of it
  // (demo_start.h; the same reading as the distributed actors').
  void begin_training_episode() {
    const Scene scene = training_scene(static_cast<uint64_t>(episodes));
    demo_start = false;
    if (plan.demo_start) {
      const uint64_t seed = derive_seed(app.seed ^ 0xD5A7, static_cast<uint64_t>(episodes));
      if (auto start = demonstration_start(env, start_expert, scene, seed, /*max_back=*/3)) {
        env.reset(start->state);
        demo_start = true;
      }
    }
    if (!demo_start) env.reset(scene);
  }

  Scene training_scene(uint64_t episode) {
    plan = curriculum ? curriculum->plan_episode() : EpisodePlan{tc.objects, tc.targets, false};
    if (!tc.curriculum) {  // demo_starts alone: the controller decides only demo_start
      plan.objects = tc.objects;
      plan.targets = tc.targets;
    }
    return random_scene(app.table, app.sim.workspace, app.scenes, plan.objects, plan.targets,
                        derive_seed(app.seed, episode));
  }
  Exploration exploration() const {
    if (tc.curriculum) return {curriculum->epsilon(), curriculum->delta()};
    const double f = double(env_steps - tc.warmup_steps) /
                     double(std::max<int64_t>(1, tc.explore_decay_steps));
    return lerp(tc.explore_start, tc.explore_end, f);
  }
  void record_demonstrations();
  bool out_of_time() const {
    return tc.wall_minutes > 0 &&
           Clock::now() - start >= std::chrono::duration<double, std::ratio<60>>(tc.wall_minutes);
  }
  // Greedy episodes of `who` (the training agent unless given).
  EvalResult greedy_episodes(const std::vector<Scene>& scenes, uint64_t seed,
                             Agent* who = nullptr);
  // The best weights (best.agent_dir()) on every scene of a suite file.
  EvalResult best_on_suite(const std::string& path);
  void save(const std::filesystem::path& dir);
  void load(const std::filesystem::path& dir);
  void run_episode_step();
  void learn();
  void log_episode();
  void progress(bool final);
};

void InProcessTrainer::Impl::learn() {
  const auto b = static_cast<std::size_t>(tc.batch_size);
  // No debt accrues before sampling can start: a warm-up's worth of updates
  // paid at once on a buffer of warm-up size would only overfit it.
  if (!buffer.can_sample(1) || !sampler.can_sample(b)) return;
  updates_due += tc.updates_per_step;
  while (updates_due >= 1 && sampler.can_sample(b)) {
    const BatchSplit split = sampler.sample(b, sample);
    last = agent->update(sample, split.demo, update_rng);
    ++updates;
    skipped_steps += last.skipped_steps;
    updates_due -= 1;
    if (tc.log_every_updates > 0 && updates % tc.log_every_updates == 0) {
      const double secs = std::chrono::duration<double>(Clock::now() - start).count();
      metrics.update(env_steps, updates, last, updates / std::max(secs, 1e-9), buffer.size(),
                     skipped_steps);
    }
  }
}

void InProcessTrainer::Impl::record_demonstrations() {
  ScriptedExpert expert;
  EpisodeRecorder demo_recorder(recorder_n_step, recorder_gamma);
  int successes = 0;
  for (int i = 0; i < tc.demo_episodes; ++i) {
    int objects = tc.objects, targets = tc.targets;
    if (tc.curriculum) {  // spread over the curriculum's object counts
      const CurriculumConfig& cc = tc.curriculum_config;
      objects = cc.min_objects + i % (cc.max_objects - cc.min_objects + 1);
      targets = curriculum->targets_for(objects);
    }
    const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, objects, targets,
                                     derive_seed(app.seed ^ 0xD3D0, i));
    env.reset(scene);
    demo_recorder.begin(env, {static_cast<uint64_t>(i), /*actor_id=*/0, false});
    expert.begin_episode(env, i);
    while (!env.done()) {
      const SlideAction a = expert.act(env);
      demo_recorder.observe(a, env.step(a));
    }
    successes += env.end() == EpisodeEnd::kSuccess ? 1 : 0;
    for (Transition& t : demo_recorder.transitions()) demo.insert(std::move(t));
    demo_recorder.clear_output();
  }
  if (tc.progress && tc.demo_episodes > 0) {
    std::fprintf(stderr, "[train] %d expert demonstrations (%d successful), %zu transitions\n",
                 tc.demo_episodes, successes, demo.size());
  }
}

void InProcessTrainer::Impl::run_episode_step() {
  AgentAction a;
  if (env_steps >= tc.warmup_steps) {
    a = agent->act(env, exploration(), episode_rng);
  } else if (auto own = agent->random_action(env, episode_rng)) {
    a = *own;  // ArbitraryTD3: random presses
  } else {
    a.slide = random_policy.act(env);
  }
  const StepResult r = step_env(env, a);
  if (a.press) {
    recorder.observe(*a.press, r);
  } else {
    recorder.observe(a.slide, r);
  }
  ++env_steps;
  for (Transition& t : recorder.transitions()) {
    try {
      buffer.insert(std::move(t));
    } catch (const std::invalid_argument& e) {
      ++rejected_transitions;  // counted in the metrics, never stored
      std::fprintf(stderr, "\ntrainer: dropped a transition: %s\n", e.what());
    }
  }
  recorder.clear_output();
  learn();
}

void InProcessTrainer::Impl::log_episode() {
  const bool success = env.end() == EpisodeEnd::kSuccess;
  recent.push_back(success);
  if (recent.size() > 100) recent.pop_front();
  metrics.episode(env_steps, episodes, plan.objects, plan.targets, env.steps(),
                  std::string(episode_end_name(env.end())), tc.curriculum ? curriculum->mu() : 0, demo_start);
  // Demo-state starts measure the easier sub-task: zeta counts random starts only.
  if (curriculum && !demo_start) {
    curriculum->report(tc.curriculum ? plan.objects : curriculum->mu(), success);
  }
}

void InProcessTrainer::Impl::progress(bool final) {
  const auto now = Clock::now();
  if (!tc.progress || (!final && now - last_progress < std::chrono::seconds(1))) return;
  last_progress = now;
  int wins = 0;
  for (bool s : recent) wins += s ? 1 : 0;
  const double secs = std::chrono::duration<double>(now - start).count();
  std::fprintf(stderr,
               "\r[train] step %lld/%lld  episodes %lld  success(last %zu) %3.0f%%  updates %lld "
               "(%.1f/s)  buffer %zu  critic %.3f  Q %.2f  eval %3.0f%%%s   %s",
               (long long)env_steps, (long long)tc.env_steps, (long long)episodes, recent.size(),
               recent.empty() ? 0.0 : 100.0 * wins / recent.size(), (long long)updates,
               updates / std::max(secs, 1e-9), buffer.size(), last.critic_loss, last.q_mean,
               100 * last_eval.success_rate,
               tc.curriculum ? ("  mu " + std::to_string(curriculum->mu())).c_str() : "",
               final ? "\n" : "");
}

InProcessTrainer::InProcessTrainer(const AppConfig& app, const TrainerConfig& trainer,
                                   const PerObjectTd3Config& agent, const ObservationConfig& observation,
                                   const ReplayConfig& replay)
    : InProcessTrainer(app, trainer, AgentConfig{Algorithm::kPerObjectTd3, agent, {}}, observation,
                       replay) {}

InProcessTrainer::~InProcessTrainer() = default;

InProcessTrainer::InProcessTrainer(const AppConfig& app, const TrainerConfig& trainer,
                                   const AgentConfig& agent, const ObservationConfig& observation,
                                   const ReplayConfig& replay)
    : impl_(std::make_unique<Impl>(app, trainer, agent, observation, replay)) {}

PerObjectTd3Agent& InProcessTrainer::agent() {
  auto* td3 = dynamic_cast<PerObjectTd3Learner*>(impl_->agent.get());
  if (td3 == nullptr) {
    throw std::logic_error("InProcessTrainer::agent(): the run's algorithm is " +
                           std::string(algorithm_name(impl_->agent->algorithm())));
  }
  return td3->td3_agent();
}

Agent& InProcessTrainer::learner() { return *impl_->agent; }

EvalResult InProcessTrainer::run() {
  Impl& s = *impl_;
  // A missing or bad suite file fails now, not after the training budget.
  if (!s.tc.eval_suite.empty()) load_suite_file(s.tc.eval_suite);
  if (s.tc.resume) {
    load_with_fallback(
        std::filesystem::path(s.tc.out_dir) / "checkpoint",
        [&](const std::filesystem::path& p) { s.load(p); },
        [](const std::string& why) { std::fprintf(stderr, "train: %s\n", why.c_str()); });
  } else {
    s.record_demonstrations();
  }
  int64_t next_eval = (s.env_steps / std::max<int64_t>(1, s.tc.eval_every_steps) + 1) *
                      s.tc.eval_every_steps;
  int64_t next_checkpoint = s.env_steps + s.tc.checkpoint_every_steps;
  while (s.env_steps < s.tc.env_steps && !s.out_of_time()) {
    s.begin_training_episode();
    s.recorder.begin(s.env, {static_cast<uint64_t>(s.episodes), 0, s.demo_start});
    s.episode_rng.seed(derive_seed(s.app.seed + 1, s.episodes));
    // The last episode is completed: every checkpoint is at an episode end.
    while (!s.env.done()) {
      s.run_episode_step();
      s.progress(false);
    }
    ++s.episodes;
    s.log_episode();
    if (s.tc.eval_every_steps > 0 && s.env_steps >= next_eval) {
      s.last_eval = evaluate(s.tc.eval_episodes, s.tc.objects, s.tc.targets, s.app.seed);
      s.best.offer(*s.agent, s.last_eval.success_rate, s.env_steps);
      next_eval += s.tc.eval_every_steps;
    }
    if (s.tc.checkpoint_every_steps > 0 && s.env_steps >= next_checkpoint) {
      save_checkpoint();
      next_checkpoint += s.tc.checkpoint_every_steps;
    }
  }
  save_checkpoint();
  s.last_eval = evaluate(s.tc.eval_episodes, s.tc.objects, s.tc.targets, s.app.seed);
  const bool final_is_best = s.best.offer(*s.agent, s.last_eval.success_rate, s.env_steps);
  s.progress(true);
  s.best_result = {s.best.env_steps(), s.best.success_rate(), std::nullopt};
  if (s.tc.eval_suite.empty()) return s.last_eval;
  const EvalResult final_suite = evaluate_suite(s.tc.eval_suite);
  s.best_result.suite = final_is_best ? final_suite : s.best_on_suite(s.tc.eval_suite);
  return final_suite;
}

BestResult InProcessTrainer::best() const { return impl_->best_result; }

EvalResult InProcessTrainer::Impl::best_on_suite(const std::string& path) {
  std::unique_ptr<Agent> saved =
      make_agent(agent_config, observation, app.sim.workspace, app.task, app.sim.primitive);
  saved->load(best.agent_dir());
  const Suite suite = load_suite_file(path);
  const EvalResult r = greedy_episodes(suite.scenes, app.seed, saved.get());
  metrics.eval(env_steps, updates, suite.name + "@best", r.episodes, r.success_rate,
               r.mean_actions, r.falls);
  return r;
}

EvalResult InProcessTrainer::Impl::greedy_episodes(const std::vector<Scene>& scenes,
                                                  uint64_t seed, Agent* who) {
  const EpisodeTally t = run_agent_episodes(eval_env, who ? *who : *agent, scenes, seed);
  return {t.episodes, t.success_rate(), t.mean_actions(), t.falls};
}

EvalResult InProcessTrainer::evaluate_suite(const std::string& path) {
  Impl& s = *impl_;
  const Suite suite = load_suite_file(path);
  const EvalResult r = s.greedy_episodes(suite.scenes, s.app.seed);
  s.metrics.eval(s.env_steps, s.updates, suite.name, r.episodes, r.success_rate, r.mean_actions,
                 r.falls);
  return r;
}

EvalResult InProcessTrainer::evaluate(int episodes, int objects, int targets, uint64_t seed) {
  Impl& s = *impl_;
  std::vector<Scene> scenes;
  for (int i = 0; i < episodes; ++i) {
    scenes.push_back(random_scene(s.app.table, s.app.sim.workspace, s.app.scenes, objects,
                                  targets, derive_seed(seed ^ kEvalSeedSalt, i)));
  }
  const EvalResult r = s.greedy_episodes(scenes, seed);
  s.metrics.eval(s.env_steps, s.updates, objects, targets, r.episodes, r.success_rate,
                 r.mean_actions, r.falls);
  return r;
}

void InProcessTrainer::Impl::save(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  agent->save(dir / "agent");
  {
    std::ofstream train_out(dir / "train.replay", std::ios::binary);
    buffer.save(train_out);
    std::ofstream demo_out(dir / "demo.replay", std::ios::binary);
    demo.save(demo_out);
  }
  std::ofstream out(dir / "trainer.txt");
  out.precision(17);
  out << "version 1\n"
      << "env_steps " << env_steps << "\nepisodes " << episodes << "\nupdates " << updates
      << "\nupdates_due " << updates_due << "\ncarry " << sampler.carry()
      << "\nrejected " << rejected_transitions << "\nupdate_rng " << update_rng << "\n";
  if (curriculum) write_curriculum_state(out, curriculum->state());
  if (!out) throw std::runtime_error("cannot write " + (dir / "trainer.txt").string());
}

void InProcessTrainer::Impl::load(const std::filesystem::path& dir) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error((dir / "trainer.txt").string() + ": " + what);
  };
  std::ifstream in(dir / "trainer.txt");
  if (!in) fail("cannot read (no checkpoint to resume from?)");
  std::string key;
  int version = 0;
  double carry = 0;
  if (!(in >> key >> version) || key != "version" || version != 1) fail("expected 'version 1'");
  auto read = [&](const char* name, auto& value) {
    if (!(in >> key >> value) || key != name) fail(std::string("expected '") + name + " ...'");
  };
  int64_t steps = 0, eps = 0, ups = 0, rejected = 0;
  double due = 0;
  std::mt19937_64 rng;
  read("env_steps", steps);
  read("episodes", eps);
  read("updates", ups);
  read("updates_due", due);
  read("carry", carry);
  read("rejected", rejected);
  read("update_rng", rng);
  std::optional<CurriculumState> course;
  if (curriculum) course = read_curriculum_state(in, (dir / "trainer.txt").string());
  // All or nothing: a bad file leaves the agent, both buffers and the
  // curriculum as they were (buffers kept in memory, small before a resume).
  std::stringstream train_was, demo_was;
  buffer.save(train_was);
  demo.save(demo_was);
  keep_agent_on_failure(*agent, [&] {
    try {
      agent->load(dir / "agent");
      std::ifstream train_in(dir / "train.replay", std::ios::binary);
      buffer.load(train_in);
      std::ifstream demo_in(dir / "demo.replay", std::ios::binary);
      demo.load(demo_in);
      if (course) curriculum->restore(*course);
    } catch (...) {
      buffer.load(train_was);
      demo.load(demo_was);
      throw;
    }
  });
  env_steps = steps;
  episodes = eps;
  updates = ups;
  updates_due = due;
  rejected_transitions = rejected;
  update_rng = rng;
  sampler.set_carry(carry);
}

void InProcessTrainer::save_checkpoint() {
  write_directory_atomically(std::filesystem::path(impl_->tc.out_dir) / "checkpoint",
                             [&](const std::filesystem::path& tmp) { impl_->save(tmp); });
}

}  // namespace flatslide
