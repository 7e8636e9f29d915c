#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

constexpr int kSeedsPerCount = 200;

bool same_bits(const Scene& a, const Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec& p = a.objects[i];
    const ObjectSpec& q = b.objects[i];
    const double pv[] = {p.shape.size_a, p.shape.size_b, p.shape.thickness,
                         p.pose.x, p.pose.y, p.pose.yaw};
    const double qv[] = {q.shape.size_a, q.shape.size_b, q.shape.thickness,
                         q.pose.x, q.pose.y, q.pose.yaw};
    if (p.shape.kind != q.shape.kind || p.target != q.target) return false;
    if (std::memcmp(pv, qv, sizeof pv) != 0) return false;
  }
  return true;
}

// Exact distance between two disjoint convex polygons (0 when they meet).
double polygon_distance(const Polygon& a, const Polygon& b) {
  if (convex_overlap(a, b)) return 0;
  double best = 1e9;
  for (int pass = 0; pass < 2; ++pass) {
    const Polygon& p = pass ? b : a;
    const Polygon& q = pass ? a : b;
    for (Vec2 v : p) {
      for (size_t i = 0; i < q.size(); ++i) {
        best = std::min(best, point_segment_distance(v, q[i], q[(i + 1) % q.size()]));
      }
    }
  }
  return best;
}

class RandomSceneCounts : public ::testing::TestWithParam<int> {};

TEST_P(RandomSceneCounts, EverySeedGivesAValidLayoutWithTheRightCounts) {
  const int n = GetParam();
  const SceneGenConfig config;
  const WorkspaceConfig workspace;
  for (int seed = 0; seed < kSeedsPerCount; ++seed) {
    const Scene s = random_scene(TableSpec{}, workspace, config, n, n / 3, seed);
    ASSERT_EQ(static_cast<int>(s.objects.size()), n) << "seed " << seed;
    ASSERT_EQ(s.target_count(), n / 3) << "seed " << seed;
    ASSERT_EQ(check_layout(s, workspace, config), "") << "seed " << seed;
    for (size_t i = 0; i < s.objects.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        ASSERT_GE(polygon_distance(world_footprint(s.objects[i]), world_footprint(s.objects[j])),
                  config.min_gap) << "seed " << seed;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ThreeSixNine, RandomSceneCounts, ::testing::Values(3, 6, 9));

TEST(RandomScene, CheckLayoutCatchesOverlapClearanceReachAndBadShapes) {
  const SceneGenConfig config;
  const Scene good = random_scene(TableSpec{}, WorkspaceConfig{}, config, 3, 1, /*seed=*/7);
  ASSERT_EQ(check_layout(good, WorkspaceConfig{}, config), "");
  Scene overlap = good;
  overlap.objects[1].pose = overlap.objects[0].pose;
  EXPECT_NE(check_layout(overlap, WorkspaceConfig{}, config), "");
  Scene near_edge = good;
  near_edge.objects[0].pose.x = near_edge.table.size_x / 2 - 0.01;
  EXPECT_NE(check_layout(near_edge, WorkspaceConfig{}, config), "");
  WorkspaceConfig short_arm;
  short_arm.reach_radius = 0.05;
  EXPECT_NE(check_layout(good, short_arm, config), "");
  Scene thick = good;
  thick.objects[2].shape.thickness = 0.05;
  EXPECT_NE(check_layout(thick, WorkspaceConfig{}, config), "");
}

TEST(TooClose, CatchesPairsCloserThanTheGapAndPassesFartherOnes) {
  const Polygon a = {{0, 0}, {0.05, 0}, {0.05, 0.05}, {0, 0.05}};
  EXPECT_TRUE(too_close(a, translated(a, {0.054, 0}), /*gap=*/0.005));
  EXPECT_FALSE(too_close(a, translated(a, {0.056, 0}), /*gap=*/0.005));
  // Diagonal neighbours: bounding rectangles 6 mm apart, so not too close.
  const Polygon tri = {{0, 0}, {0.05, 0}, {0, 0.05}};
  const Polygon far = translated(Polygon{{0.05, 0.05}, {0.05, 0.1}, {0, 0.1}}, {0.006, 0.006});
  EXPECT_FALSE(too_close(tri, far, /*gap=*/0.005));
  EXPECT_EQ(too_close(far, tri, 0.005), too_close(tri, far, 0.005));
}

TEST(RandomScene, SameSeedGivesTheSameSceneBitForBit) {
  const SceneGenConfig config;
  for (uint64_t seed : {0ULL, 1ULL, 12345ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const Scene a = random_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, seed);
    const Scene b = random_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, seed);
    EXPECT_TRUE(same_bits(a, b)) << "seed " << seed;
  }
}

TEST(RandomScene, DifferentSeedsGiveDifferentScenes) {
  const SceneGenConfig config;
  const Scene first = random_scene(TableSpec{}, WorkspaceConfig{}, config, 6, 2, /*seed=*/0);
  for (uint64_t seed = 1; seed < 50; ++seed) {
    const Scene other = random_scene(TableSpec{}, WorkspaceConfig{}, config, 6, 2, seed);
    EXPECT_FALSE(same_bits(first, other)) << "seed " << seed;
  }
}

TEST(RandomScene, AGeneratorArgumentAdvancesAndMatchesTheSeededOverload) {
  const SceneGenConfig config;
  SceneRng rng(/*seed=*/42);
  const Scene a = random_scene(TableSpec{}, WorkspaceConfig{}, config, 3, 1, rng);
  const Scene b = random_scene(TableSpec{}, WorkspaceConfig{}, config, 3, 1, rng);
  EXPECT_TRUE(same_bits(a, random_scene(TableSpec{}, WorkspaceConfig{}, config, 3, 1,
                                        /*seed=*/uint64_t{42})));
  EXPECT_FALSE(same_bits(a, b));
}

TEST(RandomScene, OnlyConfiguredShapesAppear) {
  SceneGenConfig config;
  config.shapes = {ShapeKind::kHexagon, ShapeKind::kTrapezoid};
  for (int seed = 0; seed < 20; ++seed) {
    const Scene s = random_scene(TableSpec{}, WorkspaceConfig{}, config, 9, 3, seed);
    for (const ObjectSpec& o : s.objects) EXPECT_TRUE(is_novel(o.shape.kind));
  }
}

TEST(RandomScene, ImpossibleCrowdingThrowsAMessageNamingTheCountAndTable) {
  SceneGenConfig config;
  config.max_attempts = 2000;
  try {
    random_scene(TableSpec{}, WorkspaceConfig{}, config, 60, 1, /*seed=*/1);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("60 objects"), std::string::npos) << what;
    EXPECT_NE(what.find("0.4 m x 0.32 m"), std::string::npos) << what;
  }
}

TEST(RandomScene, BadCountsAreRejected) {
  const SceneGenConfig config;
  EXPECT_THROW(random_scene(TableSpec{}, WorkspaceConfig{}, config, 3, 4, uint64_t{0}),
               std::invalid_argument);
  EXPECT_THROW(random_scene(TableSpec{}, WorkspaceConfig{}, config, -1, 0, uint64_t{0}),
               std::invalid_argument);
}

TEST(SceneRng, UniformStaysInRangeAndIndexCoversAllValues) {
  SceneRng rng(/*seed=*/3);
  int seen[5] = {};
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++seen[rng.index(5)];
  }
  for (int count : seen) EXPECT_NEAR(count, 2000, 200);
}

TEST(SceneRng, DerivedSeedsDiffer) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(5, 3), derive_seed(5, 3));
}

}  // namespace
}  // namespace flatslide
