// The app config: default.yaml, defaults, and the dump/parse round trip.
#include "flatslide/app_config.h"

#include <gtest/gtest.h>

#include <set>

namespace flatslide {
namespace {

const std::string kDefaultYaml = std::string(FLATSLIDE_SOURCE_DIR) + "/" + kDefaultAppConfigPath;

// Calls f(key, a.field, b.field) for every leaf field of the config, with
// its YAML key (a Vec2's x and y both under the key of the pair).
template <class F>
void for_each_field(const AppConfig& a, const AppConfig& b, F&& f) {
#define FIELD(key, member) f(key, a.member, b.member)
  FIELD("seed", seed);
  FIELD("physics.timestep", sim.physics.timestep);
  FIELD("physics.solver_iterations", sim.physics.solver_iterations);
  FIELD("physics.solver_tolerance", sim.physics.solver_tolerance);
  FIELD("physics.sleep_far_objects", sim.physics.sleep_far_objects);
  FIELD("physics.vertex_table_contacts", sim.physics.vertex_table_contacts);
  FIELD("physics.wake_distance", sim.physics.wake_distance);
  FIELD("physics.table_friction", sim.physics.table_friction);
  FIELD("physics.pad_friction", sim.physics.pad_friction);
  FIELD("physics.nconmax", sim.physics.nconmax);
  FIELD("physics.njmax", sim.physics.njmax);
  FIELD("pusher.pad_size", sim.pusher.pad_size);
  FIELD("pusher.pad_height", sim.pusher.pad_height);
  FIELD("pusher.press_force", sim.pusher.press_force);
  FIELD("pusher.drag_speed", sim.pusher.drag_speed);
  FIELD("pusher.drag_accel", sim.pusher.drag_accel);
  FIELD("pusher.kp", sim.pusher.kp);
  FIELD("pusher.damping", sim.pusher.damping);
  FIELD("pusher.hold_time", sim.pusher.hold_time);
  FIELD("pusher.settle_speed", sim.pusher.settle_speed);
  FIELD("pusher.settle_spin", sim.pusher.settle_spin);
  FIELD("pusher.settle_hold", sim.pusher.settle_hold);
  FIELD("pusher.settle_cap", sim.pusher.settle_cap);
  FIELD("workspace.robot_base", sim.workspace.robot_base.x);
  FIELD("workspace.robot_base", sim.workspace.robot_base.y);
  FIELD("workspace.reach_radius", sim.workspace.reach_radius);
  FIELD("workspace.reach_margin", sim.workspace.reach_margin);
  FIELD("workspace.camera_region.x_min", sim.workspace.camera_region.x_min);
  FIELD("workspace.camera_region.x_max", sim.workspace.camera_region.x_max);
  FIELD("workspace.camera_region.y_min", sim.workspace.camera_region.y_min);
  FIELD("workspace.camera_region.y_max", sim.workspace.camera_region.y_max);
  FIELD("primitive.d_min", sim.primitive.d_min);
  FIELD("primitive.d_max", sim.primitive.d_max);
  FIELD("primitive.keep_on_table", sim.primitive.keep_on_table);
  FIELD("primitive.edge_margin", sim.primitive.edge_margin);
  FIELD("primitive.guard_shoved", sim.primitive.guard_shoved);
  FIELD("task.min_overhang_fraction", task.min_overhang_fraction);
  FIELD("task.com_margin", task.com_margin);
  FIELD("task.max_steps", task.max_steps);
  FIELD("reward.sparse", reward.sparse);
  FIELD("reward.extra", reward.extra);
  FIELD("reward.extra_weight", reward.extra_weight);
  FIELD("reward.fall_penalty", reward.fall_penalty);
  FIELD("reward.shaping_weight", reward.shaping_weight);
  FIELD("reward.shaping_cap", reward.shaping_cap);
  FIELD("reward.extra_reading", reward.extra_reading);
  FIELD("table.size_x", table.size_x);
  FIELD("table.size_y", table.size_y);
  FIELD("table.graspable_edges", table.graspable);
  FIELD("scenes.shapes", scenes.shapes);
  FIELD("scenes.size_min", scenes.size_min);
  FIELD("scenes.size_max", scenes.size_max);
  FIELD("scenes.thickness_min", scenes.thickness_min);
  FIELD("scenes.thickness_max", scenes.thickness_max);
  FIELD("scenes.min_gap", scenes.min_gap);
  FIELD("scenes.edge_clearance", scenes.edge_clearance);
  FIELD("scenes.max_attempts", scenes.max_attempts);
#undef FIELD
}

void expect_same(const AppConfig& actual, const AppConfig& expected) {
  for_each_field(actual, expected, [](const char* key, const auto& a, const auto& e) {
    EXPECT_EQ(a, e) << key;
  });
}

// Every field moved off its default, still valid (awkward doubles on purpose).
AppConfig perturbed() {
  AppConfig c;
  c.seed = 18446744073709551615ull;
  PhysicsConfig& p = c.sim.physics;
  p = {0.001, 50, 1e-9, false, 0.02, false, 0.35, 1.1, 400, 1200};
  PusherConfig& u = c.sim.pusher;
  u = {0.025, 0.012, 7.5, 0.12, 1.5, 2500, 60, 0.1, 0.001, 0.04, 0.05, 2.0};
  c.sim.workspace = {{0.01, -0.2500000000000001}, 0.55, 0.03, {-0.3, 0.3, -0.25, 0.26}};
  c.sim.primitive = {0.02, 0.2 / 3, false, 0.0125, false};
  c.task = {0.3, 0.015, 20};
  c.reward = {false, false, 0.5, 3.0, 2.0, 0.4, ExtraReading::kTowardT1};
  c.table.size_x = 0.45;
  c.table.size_y = 1.0 / 3.0;
  c.table.graspable = {true, false, true, false};
  c.scenes = {{ShapeKind::kHexagon, ShapeKind::kRectangle}, 0.035, 0.11, 0.009, 0.024,
              0.004, 0.03, 777};
  return c;
}

// Dotted keys of the leaves (scalars and lists) of a YAML mapping tree.
void leaf_keys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  if (!node.IsMap()) {
    out.insert(prefix);
    return;
  }
  for (const auto& kv : node) {
    leaf_keys(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(),
              out);
  }
}

TEST(AppConfig, DefaultYamlParsesToTheStructDefaults) {
  expect_same(load_app_config(kDefaultYaml), AppConfig{});
}

TEST(AppConfig, EmptyTextGivesTheDefaults) { expect_same(parse_app_config("", "e.yaml"), AppConfig{}); }

TEST(AppConfig, DumpOfDefaultsParsesToTheDefaults) {
  expect_same(parse_app_config(dump_app_config(AppConfig{}), "dump"), AppConfig{});
}

TEST(AppConfig, PerturbedConfigDiffersFromTheDefaultsInEveryField) {
  for_each_field(perturbed(), AppConfig{}, [](const char* key, const auto& a, const auto& e) {
    EXPECT_NE(a, e) << key;
  });
}

TEST(AppConfig, DumpThenParseRoundTripsEveryFieldExactly) {
  const AppConfig original = perturbed();
  const std::string text = dump_app_config(original);
  expect_same(parse_app_config(text, "dump"), original);
  EXPECT_EQ(dump_app_config(parse_app_config(text, "dump")), text);
}

TEST(AppConfig, DumpDefaultYamlAndTheFieldListHaveTheSameKeys) {
  std::set<std::string> dumped, documented, fields;
  leaf_keys(YAML::Load(dump_app_config(AppConfig{})), "", dumped);
  leaf_keys(YAML::LoadFile(kDefaultYaml), "", documented);
  for_each_field(AppConfig{}, AppConfig{},
                 [&](const char* key, const auto&, const auto&) { fields.insert(key); });
  EXPECT_EQ(dumped, documented);
  EXPECT_EQ(dumped, fields);
}

TEST(AppConfig, ConfigReferenceDocumentsEveryKey) {
  const std::string docs = read_text_file(std::string(FLATSLIDE_SOURCE_DIR) + "/docs/config.md");
  for_each_field(AppConfig{}, AppConfig{}, [&](const char* key, const auto&, const auto&) {
    std::string quoted = "`";  // appended: GCC 12 -O3 warns falsely on "`" + string
    quoted.append(key).append("`");
    EXPECT_NE(docs.find(quoted), std::string::npos) << key;
  });
}

TEST(AppConfig, PartialSectionOverridesOnlyItsKeys) {
  const AppConfig c = parse_app_config("physics:\n  timestep: 0.001\nseed: 9\n", "p.yaml");
  EXPECT_EQ(c.sim.physics.timestep, 0.001);
  EXPECT_EQ(c.seed, 9u);
  AppConfig expected;
  expected.sim.physics.timestep = 0.001;
  expected.seed = 9;
  expect_same(c, expected);
}

TEST(AppConfig, CameraRegionKeysCanBeOverriddenOneAtATime) {
  const AppConfig c = parse_app_config("workspace:\n  camera_region: {x_max: 0.3}\n", "c.yaml");
  EXPECT_EQ(c.sim.workspace.camera_region.x_max, 0.3);
  EXPECT_EQ(c.sim.workspace.camera_region.x_min, -0.25);
}

}  // namespace
}  // namespace flatslide
