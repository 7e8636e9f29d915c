// The demonstration buffer's contents (Algorithm 1 line 4: "generate n
// reference tracks and save them in B_d"): scripted-expert episodes on
// random scenes, recorded as transitions like an actor's (same n-step
// returns and discount). Object counts cycle through [min_objects,
// max_objects] so every difficulty of the curriculum has demonstrations;
// targets follow the curriculum's rule for each count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/curriculum.h"
#include "flatslide/transition.h"

namespace flatslide {

struct DemonstrationSummary {
  int episodes = 0;
  int successes = 0;
  std::size_t transitions = 0;
};

// Records the demonstrations one episode at a time, so a service can
// interleave them with its other work.
class DemonstrationRecorder {
 public:
  DemonstrationRecorder(const AppConfig& app, const CurriculumConfig& curriculum, int episodes,
                        int n_step, double gamma, uint64_t seed);
  ~DemonstrationRecorder();
  bool done() const;
  // The next episode's transitions (empty when done()).
  std::vector<Transition> next();
  const DemonstrationSummary& summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `episodes` demonstrations, scene i from derive_seed(seed, i).
std::vector<Transition> expert_demonstrations(const AppConfig& app,
                                              const CurriculumConfig& curriculum, int episodes,
                                              int n_step, double gamma, uint64_t seed,
                                              DemonstrationSummary* summary = nullptr);

}  // namespace flatslide
