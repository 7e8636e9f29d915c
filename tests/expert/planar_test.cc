// The expert's internal planar geometry (common/expert/src/planar.h).
#include <gtest/gtest.h>

#include "planar.h"
#include "scenes.h"

namespace flatslide::expert_internal {
namespace {

Layout layout_of(const Scene& scene) {
  std::vector<ObjectState> states;
  for (const ObjectSpec& o : scene.objects) states.push_back({o.pose, 0.0075, 0, false});
  return make_layout(scene, states);
}

EdgeFrame x_max_edge(const TableSpec& table) {
  for (const EdgeFrame& e : graspable_edges(table)) {
    if (e.edge == Edge::kXMax) return e;
  }
  ADD_FAILURE() << "x_max is graspable by default";
  return {};
}

TEST(Planar, ShiftForOverhangPutsTheAimedFractionPastTheEdge) {
  // A 10 cm square at the origin: 30% past x = 0.2 means its right side at
  // 0.23, its centroid at 0.18, a shift of 0.18 m.
  Scene scene;
  scene.objects.push_back(testing::rectangle(0, 0, 0.10, 0.10, true));
  const Layout l = layout_of(scene);
  const EdgeFrame e = x_max_edge(l.table);
  const double s = shift_for_overhang(l.footprints[0], l.areas[0], l.centroids[0], e.n, e,
                                      /*fraction=*/0.3, /*margin=*/0.01);
  EXPECT_NEAR(s, 0.18, 1e-6);
  // The centroid limit wins when the aim would put it too far out.
  const double capped = shift_for_overhang(l.footprints[0], l.areas[0], l.centroids[0], e.n, e,
                                           /*fraction=*/0.45, /*margin=*/0.01);
  EXPECT_NEAR(capped, 0.19, 1e-9);
}

TEST(Planar, PlanCountsTheObstacleInTheCorridorAsABlocker) {
  const Layout l = layout_of(testing::target_boxed_in());
  const Plan p = make_plan(l, /*target=*/0, x_max_edge(l.table), ExpertConfig{}, TaskConfig{},
                           PrimitiveConfig{});
  ASSERT_EQ(p.blockers.size(), 1u);
  EXPECT_EQ(p.blockers[0], 1);
  EXPECT_FALSE(p.short_of_goal);
  EXPECT_GT(p.cost, 2.0) << "one slide plus one blocker";
}

TEST(Planar, CostToGoIsZeroWhenEveryTargetIsGraspable) {
  Scene scene;
  scene.objects.push_back(testing::rectangle(0.185, 0, 0.06, 0.06, true));
  const Layout l = layout_of(scene);
  const std::vector<bool> grasp = graspable_all(l, TaskConfig{});
  ASSERT_TRUE(grasp[0]);
  EXPECT_EQ(cost_to_go(l, grasp, ExpertConfig{}, TaskConfig{}, PrimitiveConfig{}), 0.0);
}

TEST(Planar, SmallDiscFallsShortOfTheTasksOverhang) {
  // A 4 cm disc cannot put 20% of its area past an edge with its centroid
  // 1 cm inside: the plan says so.
  Scene scene;
  ObjectSpec disc = testing::rectangle(0.0, 0.0, 0.04, 0.04, true);
  disc.shape.kind = ShapeKind::kDisc;
  scene.objects.push_back(disc);
  const Layout l = layout_of(scene);
  TaskConfig task;
  task.com_margin = 0.01;
  const Plan p = make_plan(l, 0, x_max_edge(l.table), ExpertConfig{}, task, PrimitiveConfig{});
  EXPECT_TRUE(p.short_of_goal);
}

}  // namespace
}  // namespace flatslide::expert_internal
