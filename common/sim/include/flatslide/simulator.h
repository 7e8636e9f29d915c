// MuJoCo 2.2 simulation of a clutter scene and the sliding primitive.
//
// Frames: the table frame (geometry.h); z = 0 is the table top. Objects are
// flat prisms on free joints; the pusher is a rubber pad on three slide
// joints (x, y, z) that presses on an object's top with a set force and
// drags it by friction. See docs/simulation.md for the model and phases.
//
// Not thread-safe; one Simulator per thread. Deterministic: the same scene,
// config and actions give bit-identical states on one machine.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flatslide/scene.h"
#include "flatslide/sim_actions.h"
#include "flatslide/sim_config.h"
#include "flatslide/task.h"

namespace flatslide {

// Version of the MuJoCo model a scene is built into (object geometry and
// contacts, docs/simulation.md), for files that depend on the physics but
// not only on the configuration: a demonstration file recorded under
// another version is recorded again. 2: edge radius capped against
// rolling, vertex table contacts.
inline constexpr int kSimModelVersion = 2;

// What happened when a primitive ran.
struct PrimitiveReport {
  bool executed = false;         // false: rejected, the scene is unchanged
  std::string rejected_reason;   // why, when not executed
  double executed_distance = 0;  // m, after bounds and reach clipping
  bool clipped = false;          // distance was shortened (reach or table guard)
  bool table_clipped = false;    // by the table guard (PrimitiveConfig::keep_on_table)
  bool shove_clipped = false;    // by its shove model (PrimitiveConfig::guard_shoved)
  Vec2 path_start;               // m, pad path on the table, table frame
  Vec2 path_end;
  int pressed_object = -1;       // object under the pad, -1 for none
  int mj_steps = 0;              // physics steps taken
  double mean_solver_iterations = 0;  // constraint solver iterations per step
  int max_contacts = 0;          // most contacts in one step
  double mean_contacts = 0;      // contacts per step (the main cost driver)
  std::vector<std::string> warnings;  // MuJoCo warnings raised (text)
  bool unstable = false;         // bad numbers: the physics state is void
};

// Full state: the scene description plus MuJoCo's physics state. Restoring
// it into a Simulator reproduces later steps bit for bit.
struct SimState {
  Scene scene;
  double time = 0;
  std::vector<double> qpos;
  std::vector<double> qvel;
  std::vector<double> qacc_warmstart;
};

class Simulator {
 public:
  // Builds the MuJoCo model of `scene` (objects spawned 0.5 mm above the
  // table at their poses) and lets it settle. Throws std::runtime_error
  // naming the problem if the model does not compile.
  Simulator(const SimConfig& config, const Scene& scene);
  // Rebuilds the model of `state.scene` and restores its physics state.
  Simulator(const SimConfig& config, const SimState& state);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Scene& scene() const;
  const SimConfig& config() const;
  int object_count() const;

  // Current poses (table frame) and fall flags of every object.
  std::vector<ObjectState> object_states() const;

  // Runs the whole primitive: approach (kinematic, above the clutter), press,
  // drag, lift, settle. Distance is clamped to [d_min, d_max] and shortened so
  // the pad path stays within the usable reach and, with the table guard,
  // ends edge_margin inside the table (possibly 0 m); a start out of reach, a
  // fallen or invalid object, or a non-finite argument is rejected.
  PrimitiveReport slide(const SlideAction& action);
  PrimitiveReport press_and_drag(const PressAction& action);

  SimState save() const;
  // Precondition: `state.scene` is this simulator's scene (same model).
  void restore(const SimState& state);

  double time() const;  // s of simulated time

  struct Impl;  // internal (src/sim_impl.h)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace flatslide
