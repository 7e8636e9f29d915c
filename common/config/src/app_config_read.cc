// Reading the app config: one function per YAML section, each key with its
// allowed range (docs/config.md lists the same ranges).

#include <cstdlib>
#include "app_config_internal.h"
#include "flatslide/app_config.h"

namespace flatslide {

namespace {

void read_physics(const YamlNode& node, PhysicsConfig& c) {
  MapReader r(node);
  r.read("timestep", c.timestep, closed(0.0005, 0.01));                // s
  r.read("solver_iterations", c.solver_iterations, /*lo=*/1, /*hi=*/1000);
  r.read("solver_tolerance", c.solver_tolerance, closed(0, 0.01));
  r.read("sleep_far_objects", c.sleep_far_objects);
  r.read("vertex_table_contacts", c.vertex_table_contacts);
  r.read("wake_distance", c.wake_distance, closed(0, 0.1));           // m
  r.read("table_friction", c.table_friction, closed(0.05, 2.0));
  r.read("pad_friction", c.pad_friction, closed(0.1, 3.0));
  r.read("nconmax", c.nconmax, /*lo=*/10, /*hi=*/100000);
  r.read("njmax", c.njmax, /*lo=*/30, /*hi=*/1000000);
  r.finish();
}

void read_pusher(const YamlNode& node, PusherConfig& c) {
  MapReader r(node);
  r.read("pad_size", c.pad_size, closed(0.005, 0.06));          // m
  r.read("pad_height", c.pad_height, closed(0.002, 0.05));      // m
  r.read("press_force", c.press_force, closed(0.5, 50));        // N
  r.read("drag_speed", c.drag_speed, closed(0.005, 1.0));       // m/s
  r.read("drag_accel", c.drag_accel, closed(0.05, 20));         // m/s^2
  r.read("kp", c.kp, closed(10, 100000));                       // N/m
  r.read("damping", c.damping, closed(0, 10000));               // N s/m
  r.read("hold_time", c.hold_time, closed(0, 1));               // s
  r.read("settle_speed", c.settle_speed, closed(1e-5, 0.05));   // m/s
  r.read("settle_spin", c.settle_spin, closed(1e-4, 1));        // rad/s
  r.read("settle_hold", c.settle_hold, closed(0, 1));           // s
  r.read("settle_cap", c.settle_cap, closed(0.01, 10));         // s
  r.finish();
}

// A point written as [x, y], each coordinate in `range` (metres).
Vec2 read_vec2(const YamlNode& node, const Range& range) {
  if (list_size(node) != 2) node.fail("expected [x, y], got " + node.describe());
  std::vector<double> xy;
  for_each_element(node, [&](const YamlNode& e) { xy.push_back(read_double(e, range)); });
  return {xy[0], xy[1]};
}

// A rectangle written as {x_min, x_max, y_min, y_max} (metres).
void read_rect(const YamlNode& node, Rect& rect, const Range& range) {
  MapReader r(node);
  r.read("x_min", rect.x_min, range);
  r.read("x_max", rect.x_max, range);
  r.read("y_min", rect.y_min, range);
  r.read("y_max", rect.y_max, range);
  r.finish();
}

void read_workspace(const YamlNode& node, WorkspaceConfig& c) {
  MapReader r(node);
  if (auto n = r.get("robot_base")) c.robot_base = read_vec2(*n, closed(-2, 2));
  r.read("reach_radius", c.reach_radius, closed(0.05, 2));      // m
  r.read("reach_margin", c.reach_margin, closed(0, 0.2));       // m
  if (auto n = r.get("camera_region")) read_rect(*n, c.camera_region, closed(-2, 2));
  r.finish();
}

void read_primitive(const YamlNode& node, PrimitiveConfig& c) {
  MapReader r(node);
  r.read("d_min", c.d_min, closed(0, 0.3));                     // m
  r.read("d_max", c.d_max, open_closed(0, 0.3));                // m
  r.read("keep_on_table", c.keep_on_table);
  r.read("edge_margin", c.edge_margin, closed(0, 0.1));         // m
  r.read("guard_shoved", c.guard_shoved);
  r.finish();
}

void read_task(const YamlNode& node, TaskConfig& c) {
  MapReader r(node);
  r.read("min_overhang_fraction", c.min_overhang_fraction, open_closed(0, 0.6));
  r.read("com_margin", c.com_margin, closed(0, 0.1));           // m
  r.read("max_steps", c.max_steps, /*lo=*/1, /*hi=*/200);
  r.finish();
}

void read_reward(const YamlNode& node, RewardConfig& c) {
  MapReader r(node);
  r.read("sparse", c.sparse);
  r.read("extra", c.extra);
  if (auto n = r.get("extra_reading")) {
    c.extra_reading = read_enum(*n, kAllExtraReadings, extra_reading_name);
  }
  r.read("extra_weight", c.extra_weight, closed(0, 100));
  r.read("fall_penalty", c.fall_penalty, closed(0, 1000));
  r.read("shaping_weight", c.shaping_weight, closed(0, 1000));
  r.read("shaping_cap", c.shaping_cap, open_closed(0, 10));
  r.finish();
}

void read_table(const YamlNode& node, TableSpec& table) {
  MapReader r(node);
  r.read("size_x", table.size_x, closed(0.1, 2));               // m
  r.read("size_y", table.size_y, closed(0.1, 2));               // m
  if (auto n = r.get("graspable_edges")) table.graspable = read_edge_list(*n);
  r.finish();
}

void read_scenes(const YamlNode& node, SceneGenConfig& c) {
  MapReader r(node);
  if (auto n = r.get("shapes")) c.shapes = read_shape_list(*n);
  r.read("size_min", c.size_min, closed(0.03, 0.12));           // m
  r.read("size_max", c.size_max, closed(0.03, 0.12));           // m
  r.read("thickness_min", c.thickness_min, closed(0.008, 0.025));  // m
  r.read("thickness_max", c.thickness_max, closed(0.008, 0.025));  // m
  r.read("min_gap", c.min_gap, closed(0, 0.05));                // m
  r.read("edge_clearance", c.edge_clearance, closed(0, 0.1));   // m
  r.read("max_attempts", c.max_attempts, /*lo=*/1, /*hi=*/10000000);
  r.finish();
}

// Calls read(child) when the section is present.
template <class T>
void read_section(MapReader& r, std::string_view key, void (*read)(const YamlNode&, T&), T& out) {
  if (auto n = r.get(key)) read(*n, out);
}

AppConfig read_app_config(const YamlNode& root) {
  AppConfig c;
  MapReader r(root);
  r.read("seed", c.seed);
  read_section(r, "physics", read_physics, c.sim.physics);
  read_section(r, "pusher", read_pusher, c.sim.pusher);
  read_section(r, "workspace", read_workspace, c.sim.workspace);
  read_section(r, "primitive", read_primitive, c.sim.primitive);
  read_section(r, "task", read_task, c.task);
  read_section(r, "reward", read_reward, c.reward);
  read_section(r, "table", read_table, c.table);
  read_section(r, "scenes", read_scenes, c.scenes);
  r.finish();
  return c;
}

}  // namespace

std::array<bool, 4> read_edge_list(const YamlNode& node) {
  std::array<bool, 4> graspable{};
  for_each_element(node, [&](const YamlNode& e) {
    const Edge edge = read_enum(e, kAllEdges, edge_name);
    if (graspable[static_cast<int>(edge)]) e.fail("edge listed twice");
    graspable[static_cast<int>(edge)] = true;
  });
  if (list_size(node) == 0) node.fail("at least one graspable edge is required");
  return graspable;
}

std::vector<ShapeKind> read_shape_list(const YamlNode& node) {
  std::vector<ShapeKind> shapes;
  for_each_element(node, [&](const YamlNode& e) {
    const ShapeKind kind = read_enum(e, kAllShapeKinds, shape_name);
    for (ShapeKind seen : shapes) {
      if (seen == kind) e.fail("shape listed twice");
    }
    shapes.push_back(kind);
  });
  if (shapes.empty()) node.fail("at least one shape is required");
  return shapes;
}

AppConfig parse_app_config(const std::string& yaml_text, const std::string& name_for_errors) {
  const YamlNode root = parse_yaml(yaml_text, name_for_errors);
  const AppConfig config = read_app_config(root);
  check_app_config(config, root);
  return config;
}

AppConfig load_app_config(const std::string& path) {
  return parse_app_config(read_text_file(path), path);
}

std::string repository_root() {
  const char* env = std::getenv("FLATSLIDE_ROOT");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(FLATSLIDE_SOURCE_DIR);
}

std::string default_app_config_path() {
  return repository_root() + "/" + kDefaultAppConfigPath;
}

}  // namespace flatslide
