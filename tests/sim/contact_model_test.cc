// The contact model of polygon objects (docs/simulation.md, "Edge radius"
// and "Vertex contacts"): edge capsules that do not let a thick, small
// object roll, corner spheres that make the table contacts of the edge
// capsules once instead of twice, and a model that rests upside down too.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flatslide/simulator.h"
#include "sim_fixtures.h"

namespace flatslide {
namespace {

using testing::make_object;
using testing::one_object_scene;

constexpr double kPi = std::numbers::pi;

// The triangle of sim_bench's default sample (seed 7, 3 objects, scene 3)
// that rolled over under the pad, tilt 0 to pi, while its edge capsules had
// half its thickness as radius: side 4.28 cm, 1.93 cm thick.
Scene thick_small_triangle() {
  Scene s;
  s.objects.push_back(make_object(ShapeKind::kTriangleEquilateral, 0.0, 0.0, 0.292, true,
                                  0.0428, 0.0414));
  s.objects[0].shape.thickness = 0.0193;
  return s;
}

TEST(EdgeRadiusTest, AThickSmallTriangleSlidesFlatInsteadOfRolling) {
  for (double angle : {1.0, 0.0, kPi / 2, -2.5}) {
    Simulator sim(SimConfig{}, thick_small_triangle());
    const ObjectState before = sim.object_states()[0];
    const PrimitiveReport r = sim.slide({0, 0.045, angle});
    ASSERT_TRUE(r.executed) << r.rejected_reason;
    const ObjectState after = sim.object_states()[0];
    EXPECT_LT(after.tilt, 0.05) << "angle " << angle;
    const double ex = after.pose.x - (before.pose.x + 0.045 * std::cos(angle));
    const double ey = after.pose.y - (before.pose.y + 0.045 * std::sin(angle));
    EXPECT_LT(std::hypot(ex, ey), 0.004) << "angle " << angle;
  }
}

SimConfig with_vertex_contacts(bool on) {
  SimConfig c;
  c.physics.vertex_table_contacts = on;
  return c;
}

TEST(VertexContactsTest, ObjectsRestAtTheHeightTheEdgeCapsulesGive) {
  for (ShapeKind kind : kAllShapeKinds) {
    const Scene scene = one_object_scene(kind, -0.03, -0.03, 0.4);
    const double z_vertex = Simulator(with_vertex_contacts(true), scene).object_states()[0].z;
    const double z_edges = Simulator(with_vertex_contacts(false), scene).object_states()[0].z;
    EXPECT_NEAR(z_vertex, z_edges, 5e-5) << shape_name(kind);
  }
}

// Within 1 mm and 0.02 rad: the two differ by up to 0.53 mm and 0.013 rad
// on these slides (the trapezoid along x), as much as the 5 ms step differs
// from a 1 ms one (edge capsules alone: up to 0.29 mm, 0.011 rad; measured
// with a throwaway program on these slides).
TEST(VertexContactsTest, SlidesEndWhereTheEdgeCapsulesTakeThem) {
  for (ShapeKind kind : kAllShapeKinds) {
    for (double angle : {0.0, kPi / 2, 3 * kPi / 4}) {
      const Scene scene = one_object_scene(kind, -0.03, -0.03, 0.4);
      Simulator vertex(with_vertex_contacts(true), scene);
      Simulator edges(with_vertex_contacts(false), scene);
      vertex.slide({0, 0.10, angle});
      edges.slide({0, 0.10, angle});
      const ObjectState a = vertex.object_states()[0];
      const ObjectState b = edges.object_states()[0];
      EXPECT_LT(std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y), 0.001)
          << shape_name(kind) << " angle " << angle;
      EXPECT_LT(std::abs(a.pose.yaw - b.pose.yaw), 0.02) << shape_name(kind) << " angle " << angle;
    }
  }
}

TEST(VertexContactsTest, RestoredStateContinuesBitForBitAcrossTheEdgeZone) {
  // A disc of radius 3 cm, its centre 3.5 cm from the x_max edge: its
  // footprint starts inside the 1 cm edge zone, leaves it, and comes back.
  const TableSpec table;
  Scene scene = one_object_scene(ShapeKind::kDisc, table.size_x / 2 - 0.035, 0.0);
  Simulator original(SimConfig{}, scene);
  original.slide({0, 0.06, kPi});
  const SimState saved = original.save();
  original.slide({0, 0.08, 0.0});
  original.slide({0, 0.04, kPi / 2});

  Simulator restored(SimConfig{}, saved);
  restored.slide({0, 0.08, 0.0});
  restored.slide({0, 0.04, kPi / 2});
  EXPECT_EQ(restored.save().qpos, original.save().qpos);
  EXPECT_EQ(restored.save().qvel, original.save().qvel);
}

// Object 0 of `sim` turned upside down (half a turn about its own x axis).
SimState upside_down(const Simulator& sim) {
  SimState s = sim.save();
  // qpos: the pad's three slide joints, then object 0: x y z, w x y z.
  double* q = s.qpos.data() + 3 + 3;
  const double w = q[0], z = q[3];
  q[0] = 0;
  q[1] = w;
  q[2] = z;
  q[3] = 0;
  return s;
}

TEST(ContactModelTest, AnObjectUpsideDownRestsOnTheTableAndSlides) {
  for (ShapeKind kind : kAllShapeKinds) {
    Scene scene = one_object_scene(kind, -0.03, -0.03, 0.4);
    scene.objects[0].shape.thickness = 0.02;
    Simulator sim(SimConfig{}, scene);
    sim.restore(upside_down(sim));
    ASSERT_GT(sim.object_states()[0].tilt, 3.0) << shape_name(kind);
    const PrimitiveReport r = sim.slide({0, 0.05, 0.0});
    ASSERT_TRUE(r.executed) << r.rejected_reason;
    const ObjectState after = sim.object_states()[0];
    EXPECT_FALSE(after.fell) << shape_name(kind);
    EXPECT_NEAR(after.z, 0.01, 0.0025) << shape_name(kind);
    EXPECT_GT(after.tilt, 3.0) << shape_name(kind);
  }
}

}  // namespace
}  // namespace flatslide
