// The learner's JSON-lines metrics (internal to learner/): the same line
// types and keys as the in-process trainer's, so tools/plot_metrics reads
// either.
#pragma once

#include <cstdio>
#include <filesystem>

#include "flatslide/learner.h"

namespace flatslide {

class LearnerMetrics {
 public:
  // Appends to `path` (creating its directory). Throws std::runtime_error
  // naming the path when it cannot be opened.
  explicit LearnerMetrics(const std::filesystem::path& path);
  ~LearnerMetrics();
  LearnerMetrics(const LearnerMetrics&) = delete;
  LearnerMetrics& operator=(const LearnerMetrics&) = delete;

  void episode(const LearnerCounters& c, const protocol::EpisodeResult& r, int mu);
  void update(const LearnerCounters& c, const UpdateStats& s);
  void eval(const LearnerCounters& c, const protocol::EvalReport& r);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace flatslide
