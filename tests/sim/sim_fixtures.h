// Hand-made scenes for the simulator tests.
#pragma once

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide::testing {

inline ObjectSpec make_object(ShapeKind kind, double x, double y, double yaw = 0,
                              bool target = false, double a = 0.06, double b = 0.05) {
  ObjectSpec o;
  o.shape.kind = kind;
  o.shape.size_a = a;
  o.shape.size_b = b;
  o.shape.thickness = 0.015;
  o.pose = {x, y, yaw};
  o.target = target;
  return o;
}

inline Scene one_object_scene(ShapeKind kind, double x, double y, double yaw = 0) {
  Scene s;
  s.objects.push_back(make_object(kind, x, y, yaw, /*target=*/true));
  return s;
}

inline Scene three_object_scene() {
  Scene s;
  s.objects.push_back(make_object(ShapeKind::kRectangle, -0.08, 0.0, 0.3, true));
  s.objects.push_back(make_object(ShapeKind::kTriangleEquilateral, 0.0, 0.0, 0.1));
  s.objects.push_back(make_object(ShapeKind::kDisc, 0.10, 0.08, 0.0));
  return s;
}

}  // namespace flatslide::testing
