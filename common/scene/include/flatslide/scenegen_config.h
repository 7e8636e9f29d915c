// Configuration of the random and challenging scene generators.
#pragma once

#include <vector>

#include "flatslide/scene.h"

namespace flatslide {

struct SceneGenConfig {
  // Shape families drawn uniformly; by default the non-novel ones.
  std::vector<ShapeKind> shapes = {
      ShapeKind::kTriangleEquilateral, ShapeKind::kTriangleRight,
      ShapeKind::kTriangleIsosceles, ShapeKind::kRectangle, ShapeKind::kDisc};
  double size_min = 0.04;        // m, smallest size_a / size_b drawn
  double size_max = 0.10;        // m, largest
  double thickness_min = 0.010;  // m
  double thickness_max = 0.020;  // m
  double min_gap = 0.005;        // m, clearance between object footprints
  double edge_clearance = 0.02;  // m, footprints stay this far inside the table
  int max_attempts = 5000;       // placement tries per scene before giving up
};

}  // namespace flatslide
