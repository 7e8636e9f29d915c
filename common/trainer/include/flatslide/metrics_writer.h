// JSON-lines metrics of a training run (the trainer's metrics.jsonl, which
// tools/plot_metrics draws; also written by tools/offline_train).
#pragma once

#include <cstdio>
#include <string>

#include "flatslide/per_object_td3_agent.h"

namespace flatslide {

class MetricsWriter {
 public:
  // Creates the directory and truncates the file. Throws std::runtime_error
  // naming the path when it cannot be opened.
  // `append`: continue a resumed run's file.
  MetricsWriter(const std::string& path, bool append);
  ~MetricsWriter();
  MetricsWriter(const MetricsWriter&) = delete;
  MetricsWriter& operator=(const MetricsWriter&) = delete;

  // `mu`: the curriculum's mean object count, 0 without a curriculum;
  // `demo_start`: the episode began on a demonstration state.
  void episode(int64_t env_steps, int64_t episode, int objects, int targets, int actions,
               const std::string& end, int mu, bool demo_start);
  // `skipped_steps`: optimiser steps skipped for a non-finite gradient so far
  // (UpdateStats::skipped_steps summed by the caller).
  void update(int64_t env_steps, int64_t updates, const UpdateStats& s, double updates_per_s,
              size_t buffer_size, int64_t skipped_steps);
  void eval(int64_t env_steps, int64_t updates, int objects, int targets, int episodes,
            double success_rate, double mean_actions, int falls);
  // An evaluation on a suite file.
  void eval(int64_t env_steps, int64_t updates, const std::string& suite, int episodes,
            double success_rate, double mean_actions, int falls);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace flatslide
