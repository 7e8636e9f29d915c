// The primitives' actions as plain data (no MuJoCo): what a policy outputs,
// what transitions store and what messages carry. The simulator executes
// them (simulator.h).
#pragma once

#include "flatslide/geometry.h"

namespace flatslide {

// The paper's primitive (k, d, theta): slide object k by d metres in
// direction theta (radians, table frame, 0 = +x), pressing at its centroid.
struct SlideAction {
  int object = 0;
  double distance = 0;  // m
  double angle = 0;     // rad
};

// The ArbitraryTD3 baseline's primitive (c_x, c_y, d, theta): press at an
// arbitrary table point (m, table frame) and drag, whatever lies there.
struct PressAction {
  Vec2 point;
  double distance = 0;  // m
  double angle = 0;     // rad
};

}  // namespace flatslide
