// What the networks see of one state: one column of object_dim() floats per
// object (the paper's o^k together with the state s around it):
//   - the object's feature vector (object_features.h), scaled to order one
//     (lengths in decimetres, areas in dm^2);
//   - its egocentric masks (masks.h: the table-aligned window centred on the
//     object) at a small resolution, channels chosen in config.
// The scene-wide part of s reaches every object through the SetNet context.
// Not thread-safe (owns a MaskRenderer).
#pragma once

#include <vector>

#include "flatslide/masks.h"
#include "flatslide/scene.h"
#include "flatslide/task.h"

namespace flatslide {

struct ObservationConfig {
  int ego_size = 8;            // px, R of the R x R egocentric masks (0: none)
  double ego_window = 0.30;    // m, side of the egocentric window
  bool ego_coverage = true;    // pixels hold covered area fractions (masks.h), not 0 / 1
  // Egocentric channels used, in EgoChannel order: self, others, targets,
  // table, outside.
  std::vector<bool> ego_channels = {true, true, false, true, false};
};

class ObservationBuilder {
 public:
  ObservationBuilder(const ObservationConfig& config, const WorkspaceConfig& workspace,
                     const TaskConfig& task);
  int object_dim() const { return object_dim_; }
  // Writes object_dim() x n floats, column-major (object j at out + j *
  // object_dim()). `states` index like scene.objects.
  void build(const Scene& scene, const std::vector<ObjectState>& states, float* out);
  // Whether object j may be slid (on the table, centroid in reach): the
  // objects over which k = argmax Q ranges.
  static bool slidable(const float* column);

 private:
  ObservationConfig config_;
  WorkspaceConfig workspace_;
  TaskConfig task_;
  MaskRenderer masks_;
  int channels_ = 0;
  int object_dim_ = 0;
  std::vector<float> features_, ego_;
};

}  // namespace flatslide
