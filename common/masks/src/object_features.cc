#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flatslide/masks.h"

namespace flatslide {
namespace {

float flag(bool b) { return b ? 1.0f : 0.0f; }

}  // namespace

void MaskRenderer::write_features(const Scene& scene, const std::vector<ObjectState>& states,
                                  const TaskStatus& status, float* out) {
  prepare(scene, states);
  if (status.objects.size() != states.size()) {
    throw std::invalid_argument("MaskRenderer::write_features: status of another scene");
  }
  const Rect t = scene.table.rect();
  const double reach = workspace_.usable_reach();
  for (size_t i = 0; i < states.size(); ++i) {
    const Pose2& p = states[i].pose;
    const ObjectStatus& s = status.objects[i];
    float* f = out + i * kObjectFeatureSize;
    const double base = norm(Vec2{p.x, p.y} - workspace_.robot_base);
    f[kFeatX] = static_cast<float>(p.x);
    f[kFeatY] = static_cast<float>(p.y);
    f[kFeatSinYaw] = static_cast<float>(std::sin(p.yaw));
    f[kFeatCosYaw] = static_cast<float>(std::cos(p.yaw));
    f[kFeatCircumradius] = static_cast<float>(circumradius_[i]);
    f[kFeatArea] = static_cast<float>(area_[i]);
    f[kFeatThickness] = static_cast<float>(scene.objects[i].shape.thickness);
    f[kFeatTarget] = flag(scene.objects[i].target);
    f[kFeatToXMin] = static_cast<float>(p.x - t.x_min);
    f[kFeatToXMax] = static_cast<float>(t.x_max - p.x);
    f[kFeatToYMin] = static_cast<float>(p.y - t.y_min);
    f[kFeatToYMax] = static_cast<float>(t.y_max - p.y);
    f[kFeatOverhang] = static_cast<float>(s.overhang_fraction);
    for (int e = 0; e < 4; ++e) {
      f[kFeatOverhangXMin + e] = static_cast<float>(s.overhang_past[e]);
      f[kFeatEdgeGraspableXMin + e] = flag(scene.table.graspable[e]);
    }
    f[kFeatGraspable] = flag(s.graspable);
    f[kFeatComInside] = flag(s.com_inside);
    f[kFeatGoalDistance] = static_cast<float>(std::min(s.goal_distance, kFeatFarDistance));
    f[kFeatBaseDistance] = static_cast<float>(base);
    f[kFeatReachRatio] = static_cast<float>(base / reach);
    f[kFeatReachable] = flag(s.reachable);
    f[kFeatFell] = flag(states[i].fell);
  }
}

}  // namespace flatslide
