// Hand-made scenes for the expert tests (default table, table frame, metres).
#pragma once

#include "flatslide/scene.h"

namespace flatslide::testing {

inline ObjectSpec rectangle(double x, double y, double size_a, double size_b, bool target,
                            double yaw = 0) {
  ObjectSpec o;
  o.shape.kind = ShapeKind::kRectangle;
  o.shape.size_a = size_a;
  o.shape.size_b = size_b;
  o.shape.thickness = 0.015;
  o.pose = {x, y, yaw};
  o.target = target;
  return o;
}

// One 6 x 5 cm target 4 cm from the x_max edge, one obstacle far from it.
inline Scene target_near_edge() {
  Scene s;
  s.objects.push_back(rectangle(/*x=*/0.13, /*y=*/-0.02, 0.06, 0.05, /*target=*/true));
  s.objects.push_back(rectangle(/*x=*/-0.12, /*y=*/-0.06, 0.05, 0.05, /*target=*/false));
  return s;
}

// A c3-like scene: the target's straight slides to x_max and to y_max are
// both blocked by an obstacle in front of it.
inline Scene target_boxed_in() {
  Scene s;
  s.objects.push_back(rectangle(/*x=*/0.07, /*y=*/0.02, 0.06, 0.06, /*target=*/true));
  s.objects.push_back(rectangle(/*x=*/0.15, /*y=*/0.02, 0.04, 0.09, /*target=*/false));
  s.objects.push_back(rectangle(/*x=*/0.07, /*y=*/0.10, 0.09, 0.04, /*target=*/false));
  return s;
}

}  // namespace flatslide::testing
