// Helpers of the egocentric-window tests. Window 0.30 m at 30 px: 1 cm a
// pixel; for a window centred at (cx, cy), column c spans
// x in [cx - 0.15 + 0.01 c, ...] and row r spans y down from cy + 0.15.
#pragma once

#include <vector>

#include "flatslide/masks.h"

namespace flatslide::ego_test {

inline constexpr int kR = 30;
inline constexpr int kPlane = kR * kR;

// 0.30 m at `size` px (30: 1 cm a pixel).
inline MaskConfig centimetre_window(bool coverage = false, int size = kR) {
  MaskConfig c;
  c.ego_size = size;
  c.ego_window = 0.30;
  c.ego_coverage = coverage;
  return c;
}

inline ObjectSpec square(double side, bool target = false) {
  ObjectSpec o;
  o.shape = {ShapeKind::kRectangle, side, side, 0.015};
  o.target = target;
  return o;
}

inline ObjectState at(double x, double y, double yaw = 0) {
  ObjectState s;
  s.pose = {x, y, yaw};
  return s;
}

// Object k's window, every channel.
inline std::vector<float> window(const Scene& scene, const std::vector<ObjectState>& states,
                                 int k, const MaskConfig& config = centimetre_window()) {
  MaskRenderer renderer(config, WorkspaceConfig{});
  std::vector<float> out(renderer.ego_floats_per_object(), -1.0f);
  renderer.render_egocentric(scene, states, k, out.data());
  return out;
}

inline const float* channel(const std::vector<float>& w, EgoChannel c, int r = kR) {
  return w.data() + static_cast<int>(c) * r * r;
}

}  // namespace flatslide::ego_test
