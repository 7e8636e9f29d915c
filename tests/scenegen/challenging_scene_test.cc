#include <gtest/gtest.h>

#include <stdexcept>

#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

constexpr int kSeedsPerCount = 200;

ObjectSpec square(double x, double y, bool target, double side = 0.05) {
  ObjectSpec o;
  o.shape.kind = ShapeKind::kRectangle;
  o.shape.size_a = side;
  o.shape.size_b = side;
  o.pose = {x, y, 0};
  o.target = target;
  return o;
}

// A target left of centre with one blocker toward x_max and one toward y_max.
Scene boxed_in_scene() {
  Scene s;
  s.objects = {square(-0.05, -0.03, /*target=*/true), square(0.07, -0.03, false),
               square(-0.05, 0.07, false)};
  return s;
}

class ChallengingSceneCounts : public ::testing::TestWithParam<int> {};

TEST_P(ChallengingSceneCounts, EverySeedGivesAValidChallengingLayout) {
  const int n = GetParam();
  const SceneGenConfig config;
  const WorkspaceConfig workspace;
  for (int seed = 0; seed < kSeedsPerCount; ++seed) {
    const Scene s = challenging_scene(TableSpec{}, workspace, config, n, n / 3, seed);
    ASSERT_EQ(static_cast<int>(s.objects.size()), n) << "seed " << seed;
    ASSERT_EQ(s.target_count(), n / 3) << "seed " << seed;
    ASSERT_EQ(check_layout(s, workspace, config), "") << "seed " << seed;
    ASSERT_TRUE(is_challenging(s)) << "seed " << seed;
    for (int t = 0; t < n; ++t) {
      if (!s.objects[t].target) continue;
      for (Edge e : {Edge::kXMax, Edge::kYMax}) {
        ASSERT_TRUE(corridor_blocked(s, t, e, ChallengeOptions{}.core_fraction))
            << "seed " << seed << " target " << t << " edge " << edge_name(e);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeSixNine, ChallengingSceneCounts, ::testing::Values(3, 6, 9));

TEST(IsChallenging, AcceptsATargetBlockedTowardBothGraspableEdges) {
  EXPECT_TRUE(is_challenging(boxed_in_scene()));
}

TEST(IsChallenging, RejectsASceneWithAClearPath) {
  Scene s;
  s.objects = {square(0.0, 0.0, /*target=*/true), square(-0.12, -0.08, false)};
  EXPECT_FALSE(is_challenging(s));
}

TEST(IsChallenging, RejectsASceneWhereOneCorridorIsFree) {
  Scene s = boxed_in_scene();
  s.objects.pop_back();  // the y_max blocker
  EXPECT_TRUE(corridor_blocked(s, 0, Edge::kXMax));
  EXPECT_FALSE(corridor_blocked(s, 0, Edge::kYMax));
  EXPECT_FALSE(is_challenging(s));
}

TEST(CorridorBlocked, AGrazingObstacleBlocksTheCorridorButNotItsCore) {
  Scene s = boxed_in_scene();
  s.objects[1].pose.y = -0.03 + 0.048;  // overlaps the corridor's side by 2 mm
  EXPECT_TRUE(corridor_blocked(s, 0, Edge::kXMax));
  EXPECT_FALSE(corridor_blocked(s, 0, Edge::kXMax, /*core_fraction=*/0.5));
  EXPECT_TRUE(corridor_blocked(s, 0, Edge::kYMax, /*core_fraction=*/0.5));
}

TEST(IsChallenging, AnotherTargetInTheCorridorIsNoBlocker) {
  Scene s = boxed_in_scene();
  s.objects[2].target = true;
  EXPECT_FALSE(is_challenging(s));
}

TEST(IsChallenging, IgnoresEdgesThatAreNotGraspable) {
  Scene s = boxed_in_scene();
  s.objects.pop_back();
  s.table.graspable = {false, true, false, false};  // x_max only
  EXPECT_TRUE(is_challenging(s));
}

TEST(IsChallenging, RejectsSceneWithoutTargets) {
  Scene s = boxed_in_scene();
  s.objects[0].target = false;
  EXPECT_FALSE(is_challenging(s));
}

TEST(SlideCorridor, SpansFromTheFootprintToTheEdge) {
  const TableSpec table;
  const Polygon fp = world_footprint(square(0.0, 0.0, true, /*side=*/0.04));
  const Polygon c = slide_corridor(table, fp, Edge::kXMax);
  const Rect box = bounding_rect(c);
  EXPECT_DOUBLE_EQ(box.x_min, -0.02);
  EXPECT_DOUBLE_EQ(box.x_max, table.size_x / 2);
  EXPECT_NEAR(area(c), 0.22 * 0.04, 1e-12);
  EXPECT_TRUE(is_convex_ccw(c));
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const Polygon h = convex_hull({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}});
  EXPECT_EQ(h.size(), 4u);
  EXPECT_TRUE(is_convex_ccw(h));
  EXPECT_DOUBLE_EQ(area(h), 1.0);
}

TEST(ChallengingScene, SameSeedGivesTheSameScene) {
  const SceneGenConfig config;
  const Scene a = challenging_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, uint64_t{99});
  const Scene b = challenging_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, uint64_t{99});
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].pose.x, b.objects[i].pose.x);
    EXPECT_EQ(a.objects[i].pose.yaw, b.objects[i].pose.yaw);
    EXPECT_EQ(a.objects[i].shape.size_a, b.objects[i].shape.size_a);
    EXPECT_EQ(a.objects[i].target, b.objects[i].target);
  }
  const Scene c = challenging_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, uint64_t{100});
  EXPECT_NE(a.objects[0].pose.x, c.objects[0].pose.x);
}

TEST(ChallengingScene, NeedsATargetAnObstacleAndAGraspableEdge) {
  const SceneGenConfig config;
  const WorkspaceConfig ws;
  EXPECT_THROW(challenging_scene(TableSpec{}, ws, config, 3, 0, uint64_t{0}),
               std::invalid_argument);
  EXPECT_THROW(challenging_scene(TableSpec{}, ws, config, 3, 3, uint64_t{0}),
               std::invalid_argument);
  TableSpec closed;
  closed.graspable = {false, false, false, false};
  EXPECT_THROW(challenging_scene(closed, ws, config, 3, 1, uint64_t{0}), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
