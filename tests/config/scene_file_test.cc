// Scene and suite files: exact round trips and located errors.
#include "flatslide/scene_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <random>

#include "config_error_matcher.h"

namespace flatslide {
namespace {

uint64_t bits(double v) { return std::bit_cast<uint64_t>(v); }

// A scene with awkward doubles: random poses and sizes, every shape kind.
Scene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-0.15, 0.15), yaw(-3.14159, 3.14159);
  std::uniform_real_distribution<double> density(300, 1200);
  Scene scene;
  scene.table.graspable = {rng() % 2 == 0, true, false, rng() % 2 == 0};
  for (ShapeKind kind : kAllShapeKinds) {
    ObjectSpec o;
    o.shape = {kind, 0.06 + pos(rng) / 10, 0.07 + pos(rng) / 10, 0.012 + pos(rng) / 100};
    o.pose = {pos(rng), pos(rng), yaw(rng)};
    o.target = rng() % 2 == 0;
    o.density = density(rng);
    scene.objects.push_back(o);
  }
  return scene;
}

void expect_bit_identical(const Scene& a, const Scene& b) {
  EXPECT_EQ(bits(a.table.size_x), bits(b.table.size_x));
  EXPECT_EQ(bits(a.table.size_y), bits(b.table.size_y));
  EXPECT_EQ(a.table.graspable, b.table.graspable);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec& x = a.objects[i];
    const ObjectSpec& y = b.objects[i];
    EXPECT_EQ(x.shape.kind, y.shape.kind) << i;
    EXPECT_EQ(bits(x.shape.size_a), bits(y.shape.size_a)) << i;
    EXPECT_EQ(bits(x.shape.size_b), bits(y.shape.size_b)) << i;
    EXPECT_EQ(bits(x.shape.thickness), bits(y.shape.thickness)) << i;
    EXPECT_EQ(bits(x.pose.x), bits(y.pose.x)) << i;
    EXPECT_EQ(bits(x.pose.y), bits(y.pose.y)) << i;
    EXPECT_EQ(bits(x.pose.yaw), bits(y.pose.yaw)) << i;
    EXPECT_EQ(x.target, y.target) << i;
    EXPECT_EQ(bits(x.density), bits(y.density)) << i;
  }
}

Suite random_suite() {
  std::mt19937_64 rng(/*seed=*/11);
  Suite suite{"challenging_v1", 3, 18446744073709551615ull, "scenegen random: seed=#3", {}};
  for (int i = 0; i < 20; ++i) suite.scenes.push_back(random_scene(rng));
  return suite;
}

const char* const kScene = R"(table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max]}
objects:
  - shape: rectangle
    size_a: 0.06
    size_b: 0.05
    thickness: 0.015
    pose: {x: 0.02, y: -0.01, yaw: 0.3}
    target: true
)";

TEST(SceneFile, ReadsAHandWrittenSceneWithOptionalKeysDefaulted) {
  const Scene scene = parse_scene(kScene, "s.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::kRectangle);
  EXPECT_EQ(scene.objects[0].pose.yaw, 0.3);
  EXPECT_TRUE(scene.objects[0].target);
  EXPECT_EQ(scene.objects[0].density, 700);
  EXPECT_EQ(scene.table.graspable, (std::array<bool, 4>{false, true, false, false}));
}

TEST(SceneFile, SceneFileRoundTripsBitExactly) {
  std::mt19937_64 rng(/*seed=*/5);
  const Scene scene = random_scene(rng);
  const std::string path = testing::TempDir() + "/flatslide_scene.yaml";
  save_scene_file(path, scene);
  expect_bit_identical(load_scene_file(path), scene);
  std::filesystem::remove(path);
}

TEST(SceneFile, SuiteFileRoundTripsBitExactly) {
  const Suite suite = random_suite();
  const std::string path = testing::TempDir() + "/flatslide_suite.yaml";
  save_suite_file(path, suite);
  const Suite back = load_suite_file(path);
  EXPECT_EQ(back.name, suite.name);
  EXPECT_EQ(back.version, suite.version);
  EXPECT_EQ(back.seed, suite.seed);
  EXPECT_EQ(back.generator, suite.generator);
  ASSERT_EQ(back.scenes.size(), suite.scenes.size());
  for (size_t i = 0; i < suite.scenes.size(); ++i) expect_bit_identical(back.scenes[i], suite.scenes[i]);
  EXPECT_EQ(dump_suite(back), dump_suite(suite));
  std::filesystem::remove(path);
}

TEST(SceneFile, EmptySuiteAndEmptyGeneratorRoundTrip) {
  const Suite suite{"empty", 0, 0, "", {}};
  const Suite back = parse_suite(dump_suite(suite), "e.yaml");
  EXPECT_EQ(back.generator, "");
  EXPECT_TRUE(back.scenes.empty());
}

// The message for a suite whose scene 1 (of 2) carries `bad_object`.
std::string suite_error(const std::string& bad_object) {
  std::mt19937_64 rng(/*seed=*/3);
  Suite suite{"s", 1, 2, "g", {random_scene(rng)}};
  std::string text = dump_suite(suite);
  text += "  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max]}\n";
  text += "    objects:\n" + bad_object;
  return config_error_of([&] { parse_suite(text, "suite.yaml"); });
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(SceneFile, BadShapeNameInASuiteNamesFileLineAndKey) {
  const std::string object =
      "      - shape: squre\n        size_a: 0.06\n        size_b: 0.06\n"
      "        thickness: 0.015\n        pose: {x: 0, y: 0, yaw: 0}\n";
  const std::string message = suite_error(object);
  std::mt19937_64 rng(/*seed=*/3);
  const int line = line_count(dump_suite(Suite{"s", 1, 2, "g", {random_scene(rng)}})) + 3;
  EXPECT_EQ(message.rfind("suite.yaml:" + std::to_string(line) +
                              ": scenes[1].objects[0].shape: unknown name 'squre'",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("allowed: triangle_equilateral"), std::string::npos) << message;
}

TEST(SceneFile, InvalidShapeReportsValidateShapesSentenceWithTheKey) {
  const std::string message = suite_error(
      "      - shape: disc\n        size_a: 0.2\n        size_b: 0.06\n"
      "        thickness: 0.015\n        pose: {x: 0, y: 0, yaw: 0}\n");
  EXPECT_NE(message.find(": scenes[1].objects[0]: invalid shape: size_a must be in [0.03, 0.12] m"),
            std::string::npos)
      << message;
}

TEST(SceneFile, MissingRequiredKeyIsNamed) {
  const std::string message = suite_error(
      "      - shape: disc\n        size_a: 0.06\n        size_b: 0.06\n"
      "        pose: {x: 0, y: 0, yaw: 0}\n");
  EXPECT_NE(message.find(": scenes[1].objects[0].thickness: missing"), std::string::npos)
      << message;
}

TEST(SceneFile, ObjectOffTheTableIsNamedAtItsPose) {
  const std::string message = suite_error(
      "      - shape: disc\n        size_a: 0.06\n        size_b: 0.06\n"
      "        thickness: 0.015\n        pose: {x: 0.3, y: 0, yaw: 0}\n");
  EXPECT_NE(message.find(": scenes[1].objects[0].pose: centroid (0.3, 0.0) m is off the table"),
            std::string::npos)
      << message;
}

TEST(SceneFile, WrongTypeInAPoseNamesTheFullKey) {
  const std::string message = config_error_of([] {
    std::string text = kScene;
    text.replace(text.find("yaw: 0.3"), 8, "yaw: left");
    parse_scene(text, "scene.yaml");
  });
  EXPECT_EQ(message, "scene.yaml:7: objects[0].pose.yaw: expected a number, got 'left'");
}

TEST(SceneFile, UnknownObjectKeyIsRejectedWithASuggestion) {
  const std::string message = config_error_of([] {
    parse_scene(std::string(kScene) + "    densty: 500\n", "scene.yaml");
  });
  EXPECT_NE(message.find("scene.yaml:9: objects[0].densty: unknown key"), std::string::npos)
      << message;
  EXPECT_NE(message.find("did you mean 'density'?"), std::string::npos) << message;
}

TEST(SceneFile, MissingSuiteFileNamesThePath) {
  const std::string message = config_error_of([] { load_suite_file("/nonexistent/suite.yaml"); });
  EXPECT_EQ(message.rfind("/nonexistent/suite.yaml: cannot open file", 0), 0u) << message;
}

}  // namespace
}  // namespace flatslide
