// Internal state of a Simulator, shared by its source files.
#pragma once

#include <array>
#include <vector>

#include "flatslide/simulator.h"
#include "mj_model.h"

namespace flatslide {

namespace sim_internal {

// Where one object lives in the MuJoCo model.
struct ObjectSlot {
  int body = -1;
  int qpos = -1;        // 7 values: position (m), quaternion (w x y z)
  int dof = -1;         // 6 values: linear (m/s), angular (rad/s)
  int geom_begin = 0;   // its geoms are [geom_begin, geom_end)
  int geom_end = 0;
  double mass = 0;      // kg
  double radius = 0;    // m, footprint circumradius about the centroid
  double half_thickness = 0;  // m
  std::vector<int> contype;      // as compiled (table contacts at the edge)
  std::vector<int> contype_inner;  // away from the table's edges (table_contacts.cc)
  std::vector<int> conaffinity;
};

// References the pad follows, in the table frame.
struct PadTarget {
  Vec2 xy;              // m
  Vec2 velocity;        // m/s, feed-forward for the joint damping
  double z = 0.3;       // m, pad centre height reference
};

}  // namespace sim_internal

struct Simulator::Impl {
  SimConfig config;
  Scene scene;
  sim_internal::ModelPtr model;
  sim_internal::DataPtr data;
  std::vector<sim_internal::ObjectSlot> slots;
  std::array<int, 3> pusher_qpos{};  // x, y, z
  std::array<int, 3> pusher_dof{};
  std::vector<bool> asleep;   // collisions off, gravity cancelled
  std::vector<bool> frozen;   // fell far below the table: out of the simulation
  std::vector<bool> at_edge;  // table contacts through the edge capsules
  // Table frame, footprint and its box of each object, refreshed every step
  // while it is awake; a sleeper does not move, so its entries stay exact.
  std::vector<Polygon> shapes;
  std::vector<Rect> bounds;
  std::vector<Rect> awake_bounds;       // scratch for wake_touched and sleep_resting
  std::vector<const Polygon*> awake_shapes;  // scratch, beside awake_bounds
  std::vector<int> still_steps;      // consecutive still steps of each object
  int pressed = -1;                  // object under the pad in this primitive
  sim_internal::PadTarget pad;
  long solver_iterations = 0;  // summed over steps, for PrimitiveReport
  int max_contacts = 0;
  long contact_sum = 0;

  Impl(const SimConfig& c, const Scene& s);
  void index_model();

  // Pose and height of object i from qpos.
  ObjectState object_state(int i) const;
  Vec2 object_xy(int i) const;
  Polygon current_footprint(int i) const;  // table frame, at its pose now
  double object_speed(int i) const;  // m/s
  double object_spin(int i) const;   // rad/s

  // One physics step with the pad controller applied.
  void step();
  // Steps until every awake object is still (PusherConfig settle_*) or the
  // cap is reached; returns steps taken.
  int settle();

  // Sleeping (see sleep.cc).
  void set_asleep(int i, bool sleep);
  void sleep_all_but(int pressed);
  // Footprint boxes of the awake objects, once per step (both sleep checks
  // read them).
  void refresh_bounds();
  Rect pad_bounds() const;
  // Whether a footprint (`shape`, its box `box`) is within wake_distance of
  // entry k of awake_bounds/awake_shapes.
  bool near_awake(const Rect& box, const Polygon& shape, size_t k) const;
  void wake_touched();
  void sleep_resting();
  void wake_all();
  void freeze_fallen();

  // Table contacts (see table_contacts.cc): edge capsules near the table's
  // edges, corner spheres elsewhere; for the awake objects, from `bounds`.
  bool near_table_edge(int i) const;
  void update_table_contacts();
  void apply_contype(int i);  // the awake contact types of object i's geoms

  void park_pad();
  int warning_count(int kind) const { return data->warning[kind].number; }
};

}  // namespace flatslide
