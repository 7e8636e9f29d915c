#include "flatslide/actor.h"

#include <deque>
#include <optional>
#include <stdexcept>
#include <utility>

#include "flatslide/demo_start.h"
#include "flatslide/expert.h"
#include "flatslide/nn/serialize.h"
#include "flatslide/random_policy.h"
#include "flatslide/recorder.h"
#include "flatslide/scenegen.h"
#include "flatslide/weights_codec.h"

namespace flatslide {

std::string validate(const ActorConfig& c) {
  if (c.publish_every_transitions < 1) return "actor.publish_every_transitions must be >= 1";
  if (c.objects < 1 || c.objects > kMaxObjects) return "actor.objects must be in [1, 32]";
  if (c.targets < 1 || c.targets > c.objects) return "actor.targets must be in [1, objects]";
  if (!(c.explore.epsilon >= 0 && c.explore.epsilon <= 1)) return "actor.explore.epsilon must be in [0, 1]";
  if (!(c.explore.delta >= 0 && c.explore.delta <= 2)) return "actor.explore.delta must be in [0, 2]";
  if (c.demo_max_back < 1) return "actor.demo_max_back must be >= 1";
  if (c.greedy_every < 0) return "actor.greedy_every must be >= 0";
  return "";
}

namespace {
ActorConfig checked(const ActorConfig& c) {
  if (const std::string why = validate(c); !why.empty()) throw std::invalid_argument(why);
  return c;
}
}  // namespace

struct ActorCore::Impl {
  AppConfig app;
  ActorConfig config;
  uint64_t incarnation;
  uint64_t seed;  // AppConfig::seed + id
  SlideEnv env;
  std::unique_ptr<Agent> agent;
  std::mt19937_64 act_rng;  // the agent's exploration draws, reseeded per episode
  RandomPolicy random;      // until the first weights (the agent's own random_action first)
  ScriptedExpert expert;
  EpisodeRecorder recorder;
  CurriculumController curriculum;
  bool in_episode = false;
  EpisodePlan plan;
  Scene scene;               // this episode's
  DemonstrationRun demo;     // the expert's run to a demonstration state...
  bool in_demo = false;      // ... while it is under way
  bool demo_start = false;
  bool greedy = false;  // this episode acts without exploration
  double episode_return = 0;
  uint64_t weights_version = 0, curriculum_version = 0;
  int64_t env_steps = 0, episodes = 0, demo_starts = 0, expert_steps = 0;
  uint64_t next_sequence = 0;
  std::vector<Transition> filling;
  std::deque<protocol::TransitionBatch> batches;
  std::deque<protocol::EpisodeResult> results;

  Impl(const AppConfig& a, const ActorConfig& c, const ActorModel& m, std::unique_ptr<Agent> ag,
       uint64_t inc)
      : app(a), config(checked(c)), incarnation(inc), seed(a.seed + c.id),
        env(EnvConfig{a.sim, a.task, a.reward}), agent(std::move(ag)), random(seed),
        recorder(m.replay.n_step, m.replay.gamma), curriculum(m.curriculum, seed) {
    if (!agent) throw std::invalid_argument("ActorCore: no agent");
  }

  AgentAction choose() {
    if (weights_version > 0) return agent->act(env, exploration(), act_rng);
    if (auto a = agent->random_action(env, act_rng)) return *a;
    return {random.act(env), std::nullopt};
  }

  Exploration exploration() const {
    if (greedy) return {0, 0};
    if (config.curriculum) return {curriculum.epsilon(), curriculum.delta()};
    return config.explore;
  }

  void begin_episode();
  void step_demonstration();
  void start_episode(const std::optional<DemoStart>& start);
  void finish_episode();
  void flush_batch();
};

// Draws the episode's plan and scene; a demonstration-state start first
// runs the expert (step_demonstration), one action per ActorCore::step.
void ActorCore::Impl::begin_episode() {
  plan = config.curriculum ? curriculum.plan_episode()
                           : EpisodePlan{config.objects, config.targets, false};
  const uint64_t episode_seed = derive_seed(seed, static_cast<uint64_t>(episodes));
  scene = random_scene(app.table, app.sim.workspace, app.scenes, plan.objects, plan.targets,
                       episode_seed);
  if (plan.demo_start && config.demo_starts) {
    demo.begin(env, expert, scene, episode_seed, config.demo_max_back);
    in_demo = true;
    return;
  }
  start_episode(std::nullopt);
}

void ActorCore::Impl::step_demonstration() {
  ++expert_steps;
  if (!demo.step(env, expert)) return;
  in_demo = false;
  start_episode(demo.result(env));
}

void ActorCore::Impl::start_episode(const std::optional<DemoStart>& start) {
  demo_start = start.has_value();
  if (demo_start) {
    env.reset(start->state);
    ++demo_starts;
  } else {
    env.reset(scene);
  }
  greedy = config.curriculum && config.greedy_every > 0 && !demo_start && weights_version > 0 &&
           episodes % config.greedy_every == 0;
  recorder.begin(env, {static_cast<uint64_t>(episodes), static_cast<int>(config.id), demo_start});
  const uint64_t act_seed = derive_seed(seed + 1, static_cast<uint64_t>(episodes));
  act_rng.seed(act_seed);
  random.begin_episode(env, act_seed);
  episode_return = 0;
  in_episode = true;
}

void ActorCore::Impl::finish_episode() {
  protocol::EpisodeResult r;
  r.actor_id = config.id;
  r.incarnation = incarnation;
  r.episode_id = static_cast<uint64_t>(episodes);
  r.objects = plan.objects;
  r.targets = plan.targets;
  r.success = env.end() == EpisodeEnd::kSuccess;
  r.actions = env.steps();
  r.fell = env.end() == EpisodeEnd::kFell;
  r.from_demo_state = demo_start;
  r.end = std::string(episode_end_name(env.end()));
  r.weights_version = weights_version;
  r.curriculum_version = curriculum_version;
  r.episode_return = episode_return;
  r.greedy = greedy;
  results.push_back(std::move(r));
  ++episodes;
  in_episode = false;
  flush_batch();
}

void ActorCore::Impl::flush_batch() {
  if (filling.empty()) return;
  protocol::TransitionBatch b;
  b.actor_id = config.id;
  b.incarnation = incarnation;
  b.sequence = next_sequence++;
  b.transitions = std::move(filling);
  filling.clear();
  batches.push_back(std::move(b));
}

ActorCore::ActorCore(const AppConfig& app, const ActorConfig& config, const ActorModel& model,
                     std::unique_ptr<Agent> agent, uint64_t incarnation)
    : impl_(std::make_unique<Impl>(app, config, model, std::move(agent), incarnation)) {}

ActorCore::~ActorCore() = default;

void ActorCore::step() {
  Impl& s = *impl_;
  if (!s.in_episode && !s.in_demo) s.begin_episode();
  if (s.in_demo) {
    s.step_demonstration();
    return;
  }
  const AgentAction a = s.choose();
  const StepResult r = step_env(s.env, a);
  if (a.press) {
    s.recorder.observe(*a.press, r);
  } else {
    s.recorder.observe(a.slide, r);
  }
  s.episode_return += r.reward.total;
  ++s.env_steps;
  for (Transition& t : s.recorder.transitions()) s.filling.push_back(std::move(t));
  s.recorder.clear_output();
  if (static_cast<int>(s.filling.size()) >= s.config.publish_every_transitions) s.flush_batch();
  if (s.env.done()) s.finish_episode();
}

bool ActorCore::set_weights(const protocol::WeightsPacket& packet, std::string* error) {
  try {
    unpack_weights(packet, *impl_->agent);
  } catch (const nn::WeightsError& e) {
    if (error) *error = e.what();
    return false;
  }
  impl_->weights_version = packet.version;
  return true;
}

bool ActorCore::set_curriculum(const protocol::CurriculumBroadcast& broadcast,
                               std::string* error) {
  Impl& s = *impl_;
  CurriculumState state = broadcast.state;
  const CurriculumState mine = s.curriculum.state();
  state.rng = mine.rng;            // this actor's own draws
  state.window_objects.clear();    // the learner measures zeta, not the actor
  state.window_successes.clear();
  try {
    s.curriculum.restore(state);
  } catch (const std::invalid_argument& e) {
    if (error) *error = e.what();
    return false;
  }
  s.curriculum_version = broadcast.version;
  return true;
}

bool ActorCore::take_batch(protocol::TransitionBatch& out) {
  if (impl_->batches.empty()) return false;
  out = std::move(impl_->batches.front());
  impl_->batches.pop_front();
  return true;
}

bool ActorCore::take_episode(protocol::EpisodeResult& out) {
  if (impl_->results.empty()) return false;
  out = std::move(impl_->results.front());
  impl_->results.pop_front();
  return true;
}

uint64_t ActorCore::weights_version() const { return impl_->weights_version; }
uint64_t ActorCore::curriculum_version() const { return impl_->curriculum_version; }
int64_t ActorCore::env_steps() const { return impl_->env_steps; }
int64_t ActorCore::episodes() const { return impl_->episodes; }
int64_t ActorCore::demo_starts() const { return impl_->demo_starts; }
int64_t ActorCore::expert_steps() const { return impl_->expert_steps; }

}  // namespace flatslide
