// The app config's error messages: file, line, dotted key, value and range.
#include <gtest/gtest.h>

#include <filesystem>

#include "config_error_matcher.h"
#include "flatslide/app_config.h"

namespace flatslide {
namespace {

constexpr const char* kName = "deploy/config/default.yaml";

std::string error_for(const std::string& text) {
  return config_error_of([&] { parse_app_config(text, kName); });
}

// Expects `message` to contain each of `parts`.
void expect_contains(const std::string& message, std::initializer_list<std::string> parts) {
  for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(AppConfigErrors, OutOfRangeNamesFileLineKeyAndRange) {
  EXPECT_EQ(error_for("seed: 3\nphysics:\n  timestep: 0.5\n"),
            "deploy/config/default.yaml:3: physics.timestep: 0.5 is out of range [0.0005, 0.01]");
  EXPECT_EQ(error_for("task:\n  max_steps: 0\n"),
            "deploy/config/default.yaml:2: task.max_steps: 0 is out of range [1, 200]");
}

TEST(AppConfigErrors, OpenRangeEndRejectsTheEndItself) {
  EXPECT_EQ(error_for("primitive:\n  d_max: 0\n"),
            "deploy/config/default.yaml:2: primitive.d_max: 0 is out of range (0.0, 0.3]");
  EXPECT_EQ(error_for("primitive:\n  edge_margin: 0.2\n"),
            "deploy/config/default.yaml:2: primitive.edge_margin: 0.2 is out of range [0.0, 0.1]");
  expect_contains(error_for("task:\n  min_overhang_fraction: 0.0\n"),
                  {":2:", "task.min_overhang_fraction", "(0.0, 0.6]"});
}

TEST(AppConfigErrors, UnknownKeyNamesFileLineAndKeyAndSuggestsTheNearest) {
  expect_contains(error_for("physics:\n  timestep: 0.002\n  timestpe: 0.002\n"),
                  {"deploy/config/default.yaml:3: physics.timestpe: unknown key",
                   "allowed keys: timestep, solver_iterations", "did you mean 'timestep'?"});
  expect_contains(error_for("rewards:\n  sparse: true\n"),
                  {":1: rewards: unknown key", "did you mean 'reward'?"});
}

TEST(AppConfigErrors, StringWhereANumberIsExpectedNamesTheKey) {
  EXPECT_EQ(error_for("pusher:\n  press_force: strong\n"),
            "deploy/config/default.yaml:2: pusher.press_force: expected a number, got 'strong'");
}

TEST(AppConfigErrors, MapWhereAListIsExpectedNamesTheKey) {
  EXPECT_EQ(error_for("scenes:\n  shapes: {rectangle: 1}\n"),
            "deploy/config/default.yaml:2: scenes.shapes: expected a list, got a mapping");
}

TEST(AppConfigErrors, BadShapeNameListsTheAllowedNames) {
  EXPECT_EQ(error_for("scenes:\n  shapes:\n    - rectangle\n    - rectangel\n"),
            "deploy/config/default.yaml:4: scenes.shapes[1]: unknown name 'rectangel'; allowed: "
            "triangle_equilateral, triangle_right, triangle_isosceles, rectangle, disc, hexagon, "
            "trapezoid; did you mean 'rectangle'?");
}

TEST(AppConfigErrors, BadEdgeNameListsTheAllowedNames) {
  expect_contains(error_for("table:\n  graspable_edges: [x_mx]\n"),
                  {":2: table.graspable_edges[0]: unknown name 'x_mx'",
                   "allowed: x_min, x_max, y_min, y_max"});
}

TEST(AppConfigErrors, EdgeListMustBeNonEmptyAndDistinct) {
  expect_contains(error_for("table:\n  graspable_edges: []\n"),
                  {":2: table.graspable_edges: at least one graspable edge"});
  expect_contains(error_for("table:\n  graspable_edges: [x_max, x_max]\n"),
                  {":2: table.graspable_edges[1]: edge listed twice"});
}

TEST(AppConfigErrors, RobotBaseMustBeAPairOfNumbers) {
  expect_contains(error_for("workspace:\n  robot_base: [0.0]\n"),
                  {":2: workspace.robot_base: expected [x, y], got a list"});
  expect_contains(error_for("workspace:\n  robot_base: [0.0, 5]\n"),
                  {":2: workspace.robot_base[1]: 5 is out of range [-2.0, 2.0]"});
}

TEST(AppConfigErrors, DMinAboveDMaxIsNamedAtDMin) {
  EXPECT_EQ(error_for("primitive:\n  d_max: 0.1\n  d_min: 0.2\n"),
            "deploy/config/default.yaml:3: primitive.d_min: 0.2 exceeds primitive.d_max 0.1");
}

TEST(AppConfigErrors, SizeMinAboveSizeMaxIsNamedAtSizeMin) {
  expect_contains(error_for("scenes:\n  size_min: 0.11\n"),
                  {":2: scenes.size_min: 0.11 exceeds scenes.size_max 0.1"});
}

TEST(AppConfigErrors, CameraRegionMissingTheTableIsRejected) {
  expect_contains(error_for("seed: 1\ntable:\n  size_x: 0.4\nworkspace:\n"
                            "  camera_region: {x_min: 0.3, x_max: 0.5}\n"),
                  {":2: table: the table [-0.2, 0.2] x [-0.16, 0.16] m must overlap "
                   "workspace.camera_region [0.3, 0.5] x [-0.21, 0.21] m"});
}

TEST(AppConfigErrors, CameraRegionMayCoverPartOfTheTable) {
  EXPECT_NO_THROW(parse_app_config("table:\n  size_x: 0.6\n", "c.yaml"));
}

TEST(AppConfigErrors, EmptyCameraRegionIsRejected) {
  expect_contains(error_for("workspace:\n  camera_region: {x_min: 0.3}\n"),
                  {":2: workspace.camera_region: empty region"});
}

TEST(AppConfigErrors, ReachMarginMustBeBelowTheReach) {
  expect_contains(error_for("workspace:\n  reach_radius: 0.1\n  reach_margin: 0.1\n"),
                  {":3: workspace.reach_margin: 0.1 must be less than workspace.reach_radius"});
}

TEST(AppConfigErrors, SyntaxErrorInAFileNamesThePathAndLine) {
  const std::string path = testing::TempDir() + "/flatslide_syntax.yaml";
  write_text_file(path, "seed: 1\nphysics:\n  timestep: [0.001\n  njmax: 3\n");
  const std::string message = config_error_of([&] { load_app_config(path); });
  EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
  expect_contains(message, {"YAML syntax error"});
  std::filesystem::remove(path);
}

TEST(AppConfigErrors, ValueErrorInAFileNamesThePath) {
  const std::string path = testing::TempDir() + "/flatslide_value.yaml";
  write_text_file(path, "reward:\n  extra_weight: -1\n");
  EXPECT_EQ(config_error_of([&] { load_app_config(path); }),
            path + ":2: reward.extra_weight: -1 is out of range [0.0, 100.0]");
  std::filesystem::remove(path);
}

TEST(AppConfigErrors, MissingFileNamesThePath) {
  expect_contains(config_error_of([] { load_app_config("/nonexistent/flatslide.yaml"); }),
                  {"/nonexistent/flatslide.yaml: cannot open file"});
}

TEST(AppConfigErrors, TopLevelListIsRejected) {
  expect_contains(error_for("- 1\n- 2\n"), {"default.yaml:1: expected a mapping, got a list"});
}

}  // namespace
}  // namespace flatslide
