// Per-object feature vector for a hand-made case (default table, robot base
// (0, -0.24), usable reach 0.48 m).
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "flatslide/masks.h"

namespace flatslide {
namespace {

TEST(ObjectFeatures, GraspableSquareHasHandComputedFeatures) {
  // 6 cm target square a quarter past x_max (see tests/task), and a turned
  // non-target in the middle.
  Scene scene;
  ObjectSpec sq;
  sq.shape = {ShapeKind::kRectangle, 0.06, 0.06, 0.015};
  sq.target = true;
  ObjectSpec other = sq;
  other.target = false;
  scene.objects = {sq, other};
  std::vector<ObjectState> states(2);
  states[0].pose = {0.185, 0.0, 0.0};
  states[1].pose = {-0.05, 0.02, std::numbers::pi / 6};
  const WorkspaceConfig ws;
  TaskConfig task;
  task.com_margin = 0.01;  // the hand-computed goal distance assumes 1 cm
  const TaskStatus status = evaluate_task(scene, states, ws, task);
  MaskRenderer renderer(MaskConfig{}, ws);
  std::vector<float> f(2 * kObjectFeatureSize, -7.0f);
  renderer.write_features(scene, states, status, f.data());

  const float* a = f.data();
  const double base = std::hypot(0.185, 0.24);
  const std::vector<std::pair<int, double>> want = {{kFeatX, 0.185},
                                                    {kFeatY, 0.0},
                                                    {kFeatSinYaw, 0.0},
                                                    {kFeatCosYaw, 1.0},
                                                    {kFeatCircumradius, 0.03 * std::sqrt(2.0)},
                                                    {kFeatArea, 0.0036},
                                                    {kFeatThickness, 0.015},
                                                    {kFeatTarget, 1},
                                                    {kFeatToXMin, 0.385},
                                                    {kFeatToXMax, 0.015},
                                                    {kFeatToYMin, 0.16},
                                                    {kFeatToYMax, 0.16},
                                                    {kFeatOverhang, 0.25},
                                                    {kFeatOverhangXMin, 0},
                                                    {kFeatOverhangXMax, 0.25},
                                                    {kFeatOverhangYMin, 0},
                                                    {kFeatOverhangYMax, 0},
                                                    {kFeatGraspable, 1},
                                                    {kFeatComInside, 1},
                                                    {kFeatGoalDistance, 0.005},
                                                    {kFeatBaseDistance, base},
                                                    {kFeatReachRatio, base / 0.48},
                                                    {kFeatReachable, 1},
                                                    {kFeatFell, 0},
                                                    {kFeatEdgeGraspableXMin, 0},
                                                    {kFeatEdgeGraspableXMax, 1},
                                                    {kFeatEdgeGraspableYMin, 0},
                                                    {kFeatEdgeGraspableYMax, 1}};
  ASSERT_EQ(static_cast<int>(want.size()), kObjectFeatureSize);
  for (const auto& [index, value] : want) EXPECT_NEAR(a[index], value, 1e-6) << "feature " << index;

  const float* b = f.data() + kObjectFeatureSize;
  EXPECT_NEAR(b[kFeatSinYaw], 0.5, 1e-6);
  EXPECT_NEAR(b[kFeatCosYaw], std::sqrt(3.0) / 2, 1e-6);
  EXPECT_EQ(b[kFeatTarget], 0.0f);
  EXPECT_EQ(b[kFeatGraspable], 0.0f);
  EXPECT_NEAR(b[kFeatGoalDistance], 0.13, 1e-6);  // to y = 0.15
}

TEST(ObjectFeatures, GoalDistanceIsCappedWithoutGraspableEdges) {
  Scene scene;
  scene.table.graspable = {false, false, false, false};
  ObjectSpec sq;
  sq.shape = {ShapeKind::kRectangle, 0.06, 0.06, 0.015};
  scene.objects = {sq};
  const std::vector<ObjectState> states(1);
  const TaskStatus status = evaluate_task(scene, states, WorkspaceConfig{}, TaskConfig{});
  MaskRenderer renderer(MaskConfig{}, WorkspaceConfig{});
  float f[kObjectFeatureSize];
  renderer.write_features(scene, states, status, f);
  EXPECT_EQ(f[kFeatGoalDistance], static_cast<float>(kFeatFarDistance));
}

}  // namespace
}  // namespace flatslide
