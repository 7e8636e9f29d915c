#include "flatslide/demonstrations.h"

#include "flatslide/expert.h"
#include "flatslide/recorder.h"
#include "flatslide/scenegen.h"

namespace flatslide {

struct DemonstrationRecorder::Impl {
  AppConfig app;
  CurriculumConfig curriculum;
  int episodes;
  uint64_t seed;
  SlideEnv env;
  ScriptedExpert expert;
  EpisodeRecorder recorder;
  CurriculumController rule;  // targets_for() only
  int next_episode = 0;
  DemonstrationSummary summary;

  Impl(const AppConfig& a, const CurriculumConfig& c, int n, int n_step, double gamma, uint64_t s)
      : app(a), curriculum(c), episodes(n), seed(s), env(EnvConfig{a.sim, a.task, a.reward}),
        recorder(n_step, gamma), rule(c, s) {}
};

DemonstrationRecorder::DemonstrationRecorder(const AppConfig& app,
                                             const CurriculumConfig& curriculum, int episodes,
                                             int n_step, double gamma, uint64_t seed)
    : impl_(std::make_unique<Impl>(app, curriculum, episodes, n_step, gamma, seed)) {}

DemonstrationRecorder::~DemonstrationRecorder() = default;

bool DemonstrationRecorder::done() const { return impl_->next_episode >= impl_->episodes; }

std::vector<Transition> DemonstrationRecorder::next() {
  Impl& s = *impl_;
  std::vector<Transition> out;
  if (done()) return out;
  const int i = s.next_episode++;
  const int counts = s.curriculum.max_objects - s.curriculum.min_objects + 1;
  const int objects = s.curriculum.min_objects + i % counts;
  const Scene scene = random_scene(s.app.table, s.app.sim.workspace, s.app.scenes, objects,
                                   s.rule.targets_for(objects), derive_seed(s.seed, i));
  s.env.reset(scene);
  s.recorder.begin(s.env, {static_cast<uint64_t>(i), /*actor_id=*/0, false});
  s.expert.begin_episode(s.env, static_cast<uint64_t>(i));
  while (!s.env.done()) {
    const SlideAction a = s.expert.act(s.env);
    s.recorder.observe(a, s.env.step(a));
  }
  ++s.summary.episodes;
  s.summary.successes += s.env.end() == EpisodeEnd::kSuccess ? 1 : 0;
  for (Transition& t : s.recorder.transitions()) out.push_back(std::move(t));
  s.recorder.clear_output();
  s.summary.transitions += out.size();
  return out;
}

const DemonstrationSummary& DemonstrationRecorder::summary() const { return impl_->summary; }

std::vector<Transition> expert_demonstrations(const AppConfig& app,
                                              const CurriculumConfig& curriculum, int episodes,
                                              int n_step, double gamma, uint64_t seed,
                                              DemonstrationSummary* summary) {
  DemonstrationRecorder recorder(app, curriculum, episodes, n_step, gamma, seed);
  std::vector<Transition> out;
  while (!recorder.done()) {
    for (Transition& t : recorder.next()) out.push_back(std::move(t));
  }
  if (summary) *summary = recorder.summary();
  return out;
}

}  // namespace flatslide
