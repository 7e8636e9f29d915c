#include "flatslide/observation.h"

#include <stdexcept>

namespace flatslide {

namespace {

MaskConfig mask_config(const ObservationConfig& c) {
  MaskConfig m;
  m.global_width = 1;  // unused here
  m.global_height = 1;
  m.ego_size = std::max(1, c.ego_size);
  m.ego_window = c.ego_window;
  m.ego_coverage = c.ego_coverage;
  return m;
}

// Scale of each feature (object_features.h order) to bring it near unit size.
float feature_scale(int i) {
  switch (i) {
    case kFeatX: case kFeatY: case kFeatCircumradius: case kFeatThickness:
    case kFeatToXMin: case kFeatToXMax: case kFeatToYMin: case kFeatToYMax:
    case kFeatGoalDistance: case kFeatBaseDistance:
      return 10.0f;   // metres -> decimetres
    case kFeatArea:
      return 100.0f;  // m^2 -> dm^2
    default:
      return 1.0f;
  }
}

}  // namespace

ObservationBuilder::ObservationBuilder(const ObservationConfig& config,
                                       const WorkspaceConfig& workspace, const TaskConfig& task)
    : config_(config), workspace_(workspace), task_(task), masks_(mask_config(config), workspace) {
  if (config.ego_channels.size() != kEgoChannels) {
    throw std::invalid_argument("ObservationConfig.ego_channels needs 5 flags");
  }
  for (bool b : config.ego_channels) channels_ += b ? 1 : 0;
  if (config.ego_size <= 0) channels_ = 0;
  object_dim_ = kObjectFeatureSize + channels_ * config.ego_size * config.ego_size;
}

void ObservationBuilder::build(const Scene& scene, const std::vector<ObjectState>& states,
                               float* out) {
  const int n = static_cast<int>(states.size());
  const TaskStatus status = evaluate_task(scene, states, workspace_, task_);
  features_.resize(static_cast<size_t>(n) * kObjectFeatureSize);
  masks_.write_features(scene, states, status, features_.data());
  const int plane = config_.ego_size * config_.ego_size;
  if (channels_ > 0) {
    ego_.resize(static_cast<size_t>(n) * masks_.ego_floats_per_object());
    masks_.render_egocentric_all(scene, states, ego_.data());
  }
  for (int j = 0; j < n; ++j) {
    float* col = out + static_cast<size_t>(j) * object_dim_;
    for (int i = 0; i < kObjectFeatureSize; ++i) {
      col[i] = features_[static_cast<size_t>(j) * kObjectFeatureSize + i] * feature_scale(i);
    }
    if (channels_ == 0) continue;
    const float* ego = ego_.data() + static_cast<size_t>(j) * masks_.ego_floats_per_object();
    float* dst = col + kObjectFeatureSize;
    for (int c = 0; c < kEgoChannels; ++c) {
      if (!config_.ego_channels[c]) continue;
      std::copy(ego + c * plane, ego + (c + 1) * plane, dst);
      dst += plane;
    }
  }
}

bool ObservationBuilder::slidable(const float* column) {
  return column[kFeatFell] < 0.5f && column[kFeatReachRatio] <= 1.0f;
}

}  // namespace flatslide
