// evaluate_task on hand-made scenes. Default table: 0.40 x 0.32 m, so the
// rectangle is x in [-0.20, 0.20], y in [-0.16, 0.16]; graspable edges
// x_max and y_max; robot base (0, -0.24), usable reach 0.48 m.
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "flatslide/task.h"

namespace flatslide {
namespace {

constexpr double kTol = 1e-12;
constexpr int kXMin = static_cast<int>(Edge::kXMin);
constexpr int kXMax = static_cast<int>(Edge::kXMax);
constexpr int kYMin = static_cast<int>(Edge::kYMin);
constexpr int kYMax = static_cast<int>(Edge::kYMax);

ObjectSpec square(double side, bool target) {
  ObjectSpec o;
  o.shape = {ShapeKind::kRectangle, side, side, 0.015};
  o.target = target;
  return o;
}

ObjectState at(double x, double y, double yaw = 0) {
  ObjectState s;
  s.pose = {x, y, yaw};
  return s;
}

ObjectStatus judge_one(const ObjectSpec& o, const ObjectState& s, const WorkspaceConfig& ws = {},
                       const TaskConfig& task = {}) {
  Scene scene;
  scene.objects = {o};
  return evaluate_task(scene, {s}, ws, task).objects[0];
}

TEST(EvaluateTask, SquareHalfOverAnEdgeOverhangsByHalf) {
  const ObjectStatus s = judge_one(square(0.06, true), at(0.20, 0.0));
  EXPECT_NEAR(s.overhang_fraction, 0.5, kTol);
  EXPECT_NEAR(s.overhang_past[kXMax], 0.5, kTol);
  EXPECT_NEAR(s.overhang_past[kXMin], 0.0, kTol);
  EXPECT_NEAR(s.overhang_past[kYMin], 0.0, kTol);
  EXPECT_NEAR(s.overhang_past[kYMax], 0.0, kTol);
  EXPECT_FALSE(s.com_inside);  // centroid on the edge line
  EXPECT_FALSE(s.graspable);
}

TEST(EvaluateTask, TriangleCornerOverTheTableCornerOverhangsByHandComputedFractions) {
  // Right triangle, legs 6 cm, turned by pi so its right-angle corner points
  // to +x+y and sits at (0.21, 0.17): 1 cm past both edges of the corner.
  // Beyond x = 0.20: a trapezoid 1 cm wide with sides 5 and 6 cm, 5.5 cm^2;
  // the same beyond y = 0.16; the 1 cm^2 square beyond both is shared.
  // Triangle area 18 cm^2: past each edge 5.5/18, off the table 10/18.
  ObjectSpec o;
  o.shape = {ShapeKind::kTriangleRight, 0.06, 0.06, 0.015};
  o.target = true;
  TaskConfig task;
  task.com_margin = 0.005;  // the centroid (0.19, 0.15) is 1 cm inside
  const ObjectStatus s = judge_one(o, at(0.19, 0.15, std::numbers::pi), {}, task);
  EXPECT_NEAR(s.overhang_fraction, 10.0 / 18.0, 1e-9);
  EXPECT_NEAR(s.overhang_past[kXMax], 5.5 / 18.0, 1e-9);
  EXPECT_NEAR(s.overhang_past[kYMax], 5.5 / 18.0, 1e-9);
  EXPECT_NEAR(s.overhang_past[kXMin], 0.0, kTol);
  EXPECT_TRUE(s.com_inside);
  EXPECT_TRUE(s.reachable);
  EXPECT_TRUE(s.graspable);
  EXPECT_TRUE(s.grasp_edge == kXMax || s.grasp_edge == kYMax);
}

TEST(EvaluateTask, TargetQuarterOverAGraspableEdgeIsGraspable) {
  // 6 cm square at x = 0.185: 1.5 cm (0.25) past x_max, centroid 1.5 cm in,
  // grasp point (0.1925, 0) about 0.31 m from the base.
  const ObjectStatus s = judge_one(square(0.06, true), at(0.185, 0.0));
  EXPECT_NEAR(s.overhang_past[kXMax], 0.25, 1e-9);
  EXPECT_TRUE(s.com_inside);
  EXPECT_TRUE(s.reachable);
  EXPECT_TRUE(s.graspable);
  EXPECT_EQ(s.grasp_edge, kXMax);
}

TEST(EvaluateTask, TooLittleOverhangIsNotGraspable) {
  // 0.5 cm past the edge: 0.083 < 0.2.
  const ObjectStatus s = judge_one(square(0.06, true), at(0.175, 0.0));
  EXPECT_NEAR(s.overhang_past[kXMax], 0.005 / 0.06, 1e-9);
  EXPECT_TRUE(s.com_inside);
  EXPECT_TRUE(s.reachable);
  EXPECT_FALSE(s.graspable);
  EXPECT_EQ(s.grasp_edge, -1);
}

TEST(EvaluateTask, CentroidInsideTheMarginOfTheEdgeIsNotGraspable) {
  // Centroid 0.5 cm from the edge, closer than com_margin = 1 cm.
  TaskConfig task;
  task.com_margin = 0.01;
  const ObjectStatus s = judge_one(square(0.06, true), at(0.195, 0.0), {}, task);
  EXPECT_NEAR(s.overhang_past[kXMax], 0.025 / 0.06, 1e-9);
  EXPECT_FALSE(s.com_inside);
  EXPECT_FALSE(s.graspable);
}

TEST(EvaluateTask, GraspPointOutOfReachIsNotGraspable) {
  WorkspaceConfig far;
  far.robot_base = {0.0, -1.0};  // about 1.02 m from the grasp point
  const ObjectStatus s = judge_one(square(0.06, true), at(0.185, 0.0), far);
  EXPECT_TRUE(s.com_inside);
  EXPECT_FALSE(s.reachable);
  EXPECT_FALSE(s.graspable);
}

TEST(EvaluateTask, OverhangPastANonGraspableEdgeIsNotGraspable) {
  const ObjectStatus s = judge_one(square(0.06, true), at(-0.185, 0.0));
  EXPECT_NEAR(s.overhang_past[kXMin], 0.25, 1e-9);
  EXPECT_TRUE(s.com_inside);
  EXPECT_FALSE(s.reachable);  // overhangs no graspable edge
  EXPECT_FALSE(s.graspable);
}

TEST(EvaluateTask, GraspableEdgeOnTheYSideWorksToo) {
  const ObjectStatus s = judge_one(square(0.06, true), at(0.0, 0.145));
  EXPECT_NEAR(s.overhang_past[kYMax], 0.25, 1e-9);
  EXPECT_TRUE(s.graspable);
  EXPECT_EQ(s.grasp_edge, kYMax);
}

TEST(EvaluateTask, NonTargetIsNeverGraspable) {
  const ObjectStatus s = judge_one(square(0.06, false), at(0.185, 0.0));
  EXPECT_TRUE(s.com_inside);
  EXPECT_TRUE(s.reachable);
  EXPECT_FALSE(s.graspable);
  EXPECT_FALSE(s.target);
}

TEST(EvaluateTask, FallenObjectMakesSuccessFalse) {
  Scene scene;
  scene.objects = {square(0.06, true), square(0.06, false)};
  std::vector<ObjectState> states = {at(0.185, 0.0), at(0.0, 0.0)};
  const TaskStatus ok = evaluate_task(scene, states, {}, {});
  EXPECT_TRUE(ok.all_targets_graspable);
  EXPECT_TRUE(ok.success());
  states[1].fell = true;
  const TaskStatus fell = evaluate_task(scene, states, {}, {});
  EXPECT_TRUE(fell.any_fell);
  EXPECT_TRUE(fell.objects[1].fell);
  EXPECT_TRUE(fell.all_targets_graspable);
  EXPECT_FALSE(fell.success());
}

TEST(EvaluateTask, FallenTargetIsNotGraspable) {
  ObjectState s = at(0.185, 0.0);
  s.fell = true;
  EXPECT_FALSE(judge_one(square(0.06, true), s).graspable);
}

TEST(EvaluateTask, SuccessNeedsEveryTargetGraspable) {
  Scene scene;
  scene.objects = {square(0.06, true), square(0.06, true)};
  const TaskStatus s = evaluate_task(scene, {at(0.185, 0.0), at(0.0, 0.0)}, {}, {});
  EXPECT_TRUE(s.objects[0].graspable);
  EXPECT_FALSE(s.all_targets_graspable);
  EXPECT_FALSE(s.success());
}

TEST(EvaluateTask, SceneWithoutTargetsIsNoSuccess) {
  Scene scene;
  scene.objects = {square(0.06, false)};
  EXPECT_FALSE(evaluate_task(scene, {at(0.185, 0.0)}, {}, {}).success());
}

TEST(EvaluateTask, MismatchedStateCountThrows) {
  Scene scene;
  scene.objects = {square(0.06, true)};
  EXPECT_THROW(evaluate_task(scene, {}, {}, {}), std::invalid_argument);
}

TEST(GoalDistance, IsTheDistanceToTheNearestGraspableSideOfTheShrunkTable) {
  const TableSpec table;  // goal sides: x = 0.19 (|y| <= 0.15), y = 0.15 (|x| <= 0.19)
  EXPECT_NEAR(goal_distance(table, 0.01, {0.0, 0.0}), 0.15, kTol);
  EXPECT_NEAR(goal_distance(table, 0.01, {0.1925, 0.0}), 0.0025, kTol);
  EXPECT_NEAR(goal_distance(table, 0.01, {-0.10, -0.15}), 0.29, kTol);
  EXPECT_NEAR(goal_distance(table, 0.01, {0.25, 0.25}), std::hypot(0.06, 0.10), kTol);
}

TEST(GoalDistance, IsInfiniteWithoutGraspableEdges) {
  TableSpec table;
  table.graspable = {false, false, false, false};
  EXPECT_EQ(goal_distance(table, 0.01, {0.0, 0.0}), std::numeric_limits<double>::infinity());
}

TEST(EvaluateTask, GoalDistanceIsMeasuredFromThePoseCentroid) {
  const ObjectStatus s = judge_one(square(0.06, true), at(0.1925, 0.0));
  EXPECT_NEAR(s.goal_distance, 0.0025, kTol);
}

}  // namespace
}  // namespace flatslide
