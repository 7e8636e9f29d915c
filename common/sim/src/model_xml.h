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

// Geom groups of a polygon object: the bottom ring of edge capsules, and the
// spheres at its corners that take its table contacts away from the table's
// edges (PhysicsConfig::vertex_table_contacts; table_contacts.cc).
inline constexpr int kBottomRingGroup = 1;
inline constexpr int kVertexSphereGroup = 2;
// A corner of a polygon object touches the table through the two capsules
// that meet there: two identical contacts, which MuJoCo's soft-constraint
// solution treats as one with half the regularisation R = (1 - d) / d * A.
// A vertex sphere standing for m such contacts (2, or 4 where it stands for
// its own corner and a skipped neighbour's on a ring of more than
// kMaxVertexSpheres corners) gets the impedance d' = m d / (1 + (m - 1) d) at
// both ends of MuJoCo's default solimp (0.9, 0.95), and the time constant
// scaled by dmax / dmax' so the reference acceleration's stiffness and
// damping stay those of solref (0.02, 1); only the impedance's penetration
// term differs, by 2.5-8%.
struct VertexImpedance {
  double dmin, dmax;
  double timeconst;  // s
};
VertexImpedance vertex_impedance(int m);
inline constexpr int kMaxVertexSpheres = 6;
// The contact type of a geom (compiled `contype`, `group`) while its object
// is away from the table's edges.
int inner_contype(int group, int contype);
// Every how many corners of a ring of n a vertex sphere sits.
int vertex_stride(int n);

inline constexpr double kSpawnLift = 0.0005;   // m above the table at spawn
inline constexpr double kPusherMass = 0.3;     // kg

// Mass properties of an object, from its footprint prism (exact).
struct MassProperties {
  double mass = 0;                 // kg
  double ixx = 0, iyy = 0, izz = 0, ixy = 0;  // kg m^2 about the centroid
};
MassProperties mass_properties(const ObjectSpec& object);

// Radius (m) of the edge capsules of a polygon object. Half the thickness
// (one ring of capsules spans the side) unless that rounds the bottom so far
// that a drag rolls the object over its edge: a thick, small triangle, its
// capsules almost meeting, rolled like a log under the pad. The support
// polygon (the footprint inset by the radius) keeps a clearance of
// kSupportPerThickness times the thickness around the centroid: the pad's
// drag, resisted by table friction at the bottom, tips a prism when the
// friction coefficient (0.4 by default) times its thickness exceeds that
// clearance. Never below kMinEdgeRadius. docs/simulation.md, "Edge radius".
inline constexpr double kSupportPerThickness = 0.5;
inline constexpr double kMinEdgeRadius = 0.002;  // m
double edge_radius(const ShapeSpec& shape);
// Rings of edge capsules stacked up the side (1 when the radius is half the
// thickness); the bottom ring is the one on the table while the object lies
// flat.
int edge_rings(const ShapeSpec& shape);

// Half-side (m) of the square top plate of a polygon object: centred on the
// centroid, inside the capsule edges; it gives the pad a flat top.
double plate_half_side(const ShapeSpec& shape);

// Names used in the XML: object i's body is "obj<i>", pusher joints
// "pusher_x", "pusher_y", "pusher_z", the pad geom "pad".
std::string object_body_name(int index);

std::string scene_xml(const SimConfig& config, const Scene& scene);

}  // namespace flatslide::sim_internal
