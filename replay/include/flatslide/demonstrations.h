// The demonstration buffer's contents (Algorithm 1 line 4: "generate n
// reference tracks and save them in B_d"): scripted-expert episodes on
// random scenes, recorded as transitions like an actor's (same n-step
// returns and discount). Object counts cycle through [min_objects,
// max_objects] so every difficulty of the curriculum has demonstrations;
// targets follow the curriculum's rule for each count.
//
// A demonstration file holds B_d made beforehand (tools/record_demos), so a
// run need not spend its own cores on it: FILE is a replay-buffer snapshot
// of the transitions (replay_buffer.h's format, checksummed) and FILE.txt
// says what made them. A file is used only where every field of
// DemonstrationFileInfo above `successes` matches what the run would record.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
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
// interleave them with its other work. Episode i (scene derive_seed(seed, i),
// objects min_objects + i mod the counts) is the same whoever records it;
// a recorder records i = first, first + stride, ... below `episodes`.
class DemonstrationRecorder {
 public:
  DemonstrationRecorder(const AppConfig& app, const CurriculumConfig& curriculum, int episodes,
                        int n_step, double gamma, uint64_t seed, int first = 0, int stride = 1);
  ~DemonstrationRecorder();
  bool done() const;
  // The next episode's transitions (empty when done()).
  std::vector<Transition> next();
  const DemonstrationSummary& summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `episodes` demonstrations, scene i from derive_seed(seed, i), in episode
// order; `threads` recorders share the episodes (the result does not depend
// on how many); `finished`, when given, counts the episodes done (for a
// progress line on another thread).
std::vector<Transition> expert_demonstrations(const AppConfig& app,
                                              const CurriculumConfig& curriculum, int episodes,
                                              int n_step, double gamma, uint64_t seed,
                                              DemonstrationSummary* summary = nullptr,
                                              int threads = 1,
                                              std::atomic<int>* finished = nullptr);

struct DemonstrationFileInfo {
  int episodes = 0;
  uint64_t seed = 0;            // the recorder's seed
  int n_step = 0;
  double gamma = 0;
  uint64_t settings = 0;        // demonstration_settings(): world and curriculum
  int successes = 0;            // what the file holds (not compared)
  std::size_t transitions = 0;
};

// FNV-1a 64 of what a demonstration depends on besides the fields above:
// the world (dump_app_config, its seed left out: the recorder's is the
// `seed` field), the curriculum's object counts and target
// rule, and the simulator's model version (kSimModelVersion).
uint64_t demonstration_settings(const AppConfig& app, const CurriculumConfig& curriculum);

// Writes FILE and FILE.txt (each through an fsynced .tmp file and a rename:
// write_file_atomically); throws std::runtime_error naming the file that
// could not be written.
void write_demonstration_file(const std::filesystem::path& file,
                              const std::vector<Transition>& transitions,
                              const DemonstrationFileInfo& info);
// Reads FILE.txt, then FILE; throws std::runtime_error naming the file and
// what is wrong: missing, unreadable, a bad snapshot, or the first field
// that differs from `expected` (with both values).
std::vector<Transition> read_demonstration_file(const std::filesystem::path& file,
                                                const DemonstrationFileInfo& expected,
                                                DemonstrationFileInfo* found = nullptr);
// "" when FILE.txt exists and its fields match `expected`, else the reason.
std::string demonstration_file_mismatch(const std::filesystem::path& file,
                                        const DemonstrationFileInfo& expected);

}  // namespace flatslide
