// make_act_veto (flatslide/act_veto.h): which proposals it vetoes in a
// hand-made state, judged from poses and shapes as the primitive plans them.
#include <gtest/gtest.h>

#include "flatslide/act_veto.h"
#include "flatslide/env.h"

namespace flatslide {
namespace {

ObjectSpec box(double x, double y, bool target) {
  ObjectSpec o;
  o.shape.kind = ShapeKind::kRectangle;
  o.shape.size_a = 0.06;
  o.shape.size_b = 0.05;
  o.shape.thickness = 0.015;
  o.pose = {x, y, 0};
  o.target = target;
  return o;
}

// Object 0: a target overhanging x_max by 1.5 cm; 1: an obstacle 4 mm of
// guard room from x_min (centroid 1 cm inside, margin 6 mm); 2: a target in
// the open. Default 40 x 32 cm table.
Scene edge_scene() {
  Scene s;
  s.objects = {box(0.185, 0.0, true), box(-0.19, 0.0, false), box(0.0, 0.08, true)};
  return s;
}

PerObjectTd3Agent agent_with(double veto_drag_m, bool veto_graspable, int object_dim) {
  PerObjectTd3Config c;
  c.veto_drag_m = veto_drag_m;
  c.veto_graspable = veto_graspable;
  return PerObjectTd3Agent(object_dim, c, PrimitiveConfig{});
}

TEST(ActVetoTest, OffIsEmpty) {
  SlideEnv env(EnvConfig{});
  env.reset(edge_scene());
  EXPECT_FALSE(make_act_veto(env, agent_with(0, false, 4)));
}

TEST(ActVetoTest, AGraspableTargetIsVetoedOnlyWithVetoGraspable) {
  SlideEnv env(EnvConfig{});
  env.reset(edge_scene());
  ASSERT_TRUE(env.status().objects[0].graspable);
  ASSERT_FALSE(env.status().objects[2].graspable);
  const PerObjectTd3Agent on = agent_with(0, true, 4);
  const ActVeto veto = make_act_veto(env, on);
  EXPECT_TRUE(veto(0, 0.0f, 0.5f));
  EXPECT_FALSE(veto(2, 0.0f, 0.5f));
  EXPECT_FALSE(veto(1, 1.0f, -1.0f));  // a 4 mm drag, but veto_drag_m is off
}

TEST(ActVetoTest, ADragTheGuardCutsShorterThanTheThresholdIsVetoed) {
  SlideEnv env(EnvConfig{});
  env.reset(edge_scene());
  const PerObjectTd3Agent on = agent_with(0.005, false, 4);
  const ActVeto veto = make_act_veto(env, on);
  EXPECT_TRUE(veto(1, 1.0f, -1.0f));   // toward x_min: 4 mm of room
  EXPECT_FALSE(veto(1, 1.0f, 0.0f));   // toward x_max: the full 15 cm
  EXPECT_FALSE(veto(0, 0.0f, 1.0f));   // graspable, but veto_graspable is off
  const PerObjectTd3Agent tight = agent_with(0.003, false, 4);
  EXPECT_FALSE(make_act_veto(env, tight)(1, 1.0f, -1.0f));  // 4 mm >= 3 mm
}

}  // namespace
}  // namespace flatslide
