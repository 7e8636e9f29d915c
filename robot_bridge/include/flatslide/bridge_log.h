// The bridge's run folder: one JSON line per step and per episode
// (steps.jsonl), and with pictures on, per step the camera image with the
// tags found and the planned drag drawn (EPISODE_stepN.png), and the
// image's own object mask beside the catalogue poses' mask, with their IoU
// (EPISODE_stepN_masks.png; the IoU goes into the step's JSON line).
#pragma once

#include <fstream>
#include <string>

#include <opencv2/core.hpp>

#include "flatslide/bridge_policy.h"
#include "flatslide/perception.h"
#include "flatslide/tool_path.h"

namespace flatslide {

struct EpisodeReport;

struct StepRecord {
  std::string episode;
  int step = 0;
  const cv::Mat* image = nullptr;
  const Perception* perception = nullptr;
  const ObjectCatalogue* catalogue = nullptr;
  const Decision* decision = nullptr;   // null: none was made
  const ToolPath* path = nullptr;       // null: none was planned
  std::string check;                    // check_path's verdict ("" = within every limit)
  std::string outcome;                  // what the loop did with it
  double perceive_ms = 0, decide_ms = 0;
};

class BridgeLog {
 public:
  // Creates `dir`; throws std::runtime_error naming it when it cannot.
  BridgeLog(const std::string& dir, bool pictures);
  void step(const StepRecord& r);
  void episode(const std::string& name, const EpisodeReport& r);
  const std::string& dir() const { return dir_; }

 private:
  // Writes the step's pictures; the mask IoU, or a negative number when none.
  double pictures(const StepRecord& r);
  std::string dir_;
  bool pictures_;
  std::ofstream jsonl_;
};

}  // namespace flatslide
