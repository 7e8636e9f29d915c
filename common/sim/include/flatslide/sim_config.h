// Configuration of the MuJoCo simulation and the sliding primitive.
// Plain data with documented defaults; parsed and validated by common/config.
#pragma once

#include "flatslide/geometry.h"

namespace flatslide {

struct PhysicsConfig {
  double timestep = 0.005;          // s; 0.001 is the accuracy reference
  int solver_iterations = 20;       // Newton iterations per step
  double solver_tolerance = 1e-6;
  bool sleep_far_objects = true;    // freeze objects away from the pusher
  double wake_distance = 0.01;      // m; a frozen object wakes this close
  // Objects away from the table's edges touch the table at their corners
  // only (one sphere each, not the two edge capsules meeting there); the
  // same contacts, half as many. docs/simulation.md, "Vertex contacts".
  bool vertex_table_contacts = true;
  double table_friction = 0.4;      // object-table sliding friction
  double pad_friction = 1.2;        // rubber pad on object tops
  int nconmax = 250;                // MuJoCo 2.2 contact buffer
  int njmax = 750;                  // MuJoCo 2.2 constraint rows
};

// The pusher: a rubber pad on three slide joints (x, y, z in the table
// frame), PD-controlled toward a moving reference.
struct PusherConfig {
  double pad_size = 0.02;           // m, square pad side
  double pad_height = 0.01;         // m, pad thickness
  double press_force = 5.0;         // N, downward force on the object top
  double drag_speed = 0.1;          // m/s, trapezoidal profile cruise speed
  double drag_accel = 1.0;          // m/s^2
  double kp = 3000.0;               // N/m, x/y stiffness toward the reference
  double damping = 77.0;            // N s/m, x/y joint damping
  double hold_time = 0.03;          // s, before and after the drag
  double settle_speed = 0.002;      // m/s, objects count as still below this
  double settle_spin = 0.05;        // rad/s
  double settle_hold = 0.03;        // s, still for this long ends settling
  double settle_cap = 1.5;          // s, settling stops here regardless
};

// Where the robot is and what it can reach, in the table frame.
struct WorkspaceConfig {
  Vec2 robot_base{0.0, -0.24};      // m, UR3 base axis on the table plane
  double reach_radius = 0.5;        // m, UR3 reach from its base
  double reach_margin = 0.02;       // m, kept free inside the reach
  // Region the camera sees (global masks span it), metres, table frame.
  Rect camera_region{-0.25, 0.25, -0.21, 0.21};
  double usable_reach() const { return reach_radius - reach_margin; }
};

// Bounds of the sliding primitive (k, d, theta).
struct PrimitiveConfig {
  double d_min = 0.01;              // m (0.01: no zero-length slides, docs/learning.md)
  double d_max = 0.15;              // m
  // The table guard: a drag is shortened so the pad's path ends at least
  // edge_margin inside every table edge (the pad presses a slid object at
  // its centroid, so no slide carries a centroid off the table by itself).
  // docs/simulation.md, "Table guard".
  bool keep_on_table = true;
  double edge_margin = 0.006;       // m, from each table edge, inward
  // With keep_on_table, also guard the objects the slid one shoves, as a
  // straight-push model predicts them (flatslide/table_guard.h).
  bool guard_shoved = true;
};

struct SimConfig {
  PhysicsConfig physics;
  PusherConfig pusher;
  WorkspaceConfig workspace;
  PrimitiveConfig primitive;
};

}  // namespace flatslide
