// Generation of the MuJoCo 2.2 XML for a scene (internal to common/sim).
#pragma once

#include <string>

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide::sim_internal {

// Collision bits. Bit 0: table contact (the table; rectangles; capsule
// edges of polygon objects). Bit 1: the pad. Bit 2: object against object
// (capsule edges; rectangles). The top plate of a polygon object collides
// only with the pad. (Corner spheres in place of capsules on the table halve
// the contacts but lose the support along the table edge: objects with the
// centre of mass on the table tipped over. Capsules it is.)
inline constexpr int kTableBit = 1;
inline constexpr int kPadBit = 2;
inline constexpr int kObjectBit = 4;
inline constexpr double kPlateHalfHeight = 0.001;  // m

inline constexpr double kSpawnLift = 0.0005;   // m above the table at spawn
inline constexpr double kPusherMass = 0.3;     // kg

// Mass properties of an object, from its footprint prism (exact).
struct MassProperties {
  double mass = 0;                 // kg
  double ixx = 0, iyy = 0, izz = 0, ixy = 0;  // kg m^2 about the centroid
};
MassProperties mass_properties(const ObjectSpec& object);

// Half-side (m) of the square top plate of a polygon object: centred on the
// centroid, inside the capsule edges; it gives the pad a flat top.
double plate_half_side(const ShapeSpec& shape);

// Names used in the XML: object i's body is "obj<i>", pusher joints
// "pusher_x", "pusher_y", "pusher_z", the pad geom "pad".
std::string object_body_name(int index);

std::string scene_xml(const SimConfig& config, const Scene& scene);

}  // namespace flatslide::sim_internal
