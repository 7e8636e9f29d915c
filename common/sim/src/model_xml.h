// Generation of the MuJoCo 2.2 XML for a scene (internal to common/sim).
#pragma once

#include <string>

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide::sim_internal {

// Collision bits. Table, object edges and boxes collide with each other
// (bit 0); the pad collides with the table, object edges and boxes and with
// the top plates (bit 1). A top plate collides only with the pad.
inline constexpr int kBodyBit = 1;
inline constexpr int kPadBit = 2;

inline constexpr double kSpawnLift = 0.0005;   // m above the table at spawn
inline constexpr double kPusherMass = 0.3;     // kg
inline constexpr double kPlateHalfHeight = 0.001;  // m

// Mass properties of an object, from its footprint prism (exact).
struct MassProperties {
  double mass = 0;                 // kg
  double ixx = 0, iyy = 0, izz = 0, ixy = 0;  // kg m^2 about the centroid
};
MassProperties mass_properties(const ObjectSpec& object);

// Half-side (m) of the square top plate the pad presses on, centred on the
// centroid and inside the capsule edges.
double plate_half_side(const ShapeSpec& shape);

// Names used in the XML: object i's body is "obj<i>", pusher joints
// "pusher_x", "pusher_y", "pusher_z", the pad geom "pad".
std::string object_body_name(int index);

std::string scene_xml(const SimConfig& config, const Scene& scene);

}  // namespace flatslide::sim_internal
