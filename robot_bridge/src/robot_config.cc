#include "flatslide/robot_config.h"

#include <cmath>
#include <numbers>

#include "flatslide/app_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {

namespace {

// A list of exactly N numbers in `range` at `key`, when present.
template <size_t N>
std::optional<YamlNode> read_numbers(MapReader& r, std::string_view key,
                                     std::array<double, N>& field, const Range& range) {
  std::optional<YamlNode> n = r.get(key);
  if (!n) return n;
  if (list_size(*n) != N) n->fail("expected a list of " + std::to_string(N) + " numbers");
  size_t i = 0;
  for_each_element(*n, [&](const YamlNode& e) { field[i++] = read_double(e, range); });
  return n;
}

// [low, high] in metres.
void read_pair(MapReader& r, std::string_view key, std::array<double, 2>& field) {
  const std::optional<YamlNode> n = read_numbers(r, key, field, closed(-2, 2));
  if (n && field[0] >= field[1]) n->fail("low must be below high");
}

void read_table(const YamlNode& node, TableInBase& t) {
  MapReader r(node);
  r.read("x", t.x, closed(-2, 2));
  r.read("y", t.y, closed(-2, 2));
  r.read("z", t.z, closed(-1, 1));
  r.read("yaw", t.yaw, closed(-std::numbers::pi, std::numbers::pi));
  r.finish();
}

void read_motion(const YamlNode& node, MotionConfig& m) {
  MapReader r(node);
  r.read("approach_height", m.approach_height, closed(0.005, 0.2));
  r.read("press_depth", m.press_depth, closed(0, 0.05));
  r.read("move_speed", m.move_speed, open_closed(0, 3));
  r.read("move_accel", m.move_accel, open_closed(0, 150));
  r.read("drag_speed", m.drag_speed, open_closed(0, 3));
  r.read("drag_accel", m.drag_accel, open_closed(0, 150));
  read_numbers(r, "retreat", m.retreat, closed(-2, 2));
  read_numbers(r, "tool_rotation", m.tool_rotation, closed(-7, 7));
  r.finish();
}

void read_limits(const YamlNode& node, SafetyLimits& l) {
  MapReader r(node);
  read_pair(r, "box_x", l.box_x);
  read_pair(r, "box_y", l.box_y);
  r.read("z_min", l.z_min, closed(-0.05, 0.5));
  r.read("z_max", l.z_max, closed(0, 1));
  // Caps of the trusted drivers (ur_rtde): 3 m/s, 150 m/s^2.
  r.read("max_speed", l.max_speed, open_closed(0, 3));
  r.read("max_accel", l.max_accel, open_closed(0, 150));
  r.read("max_press_depth", l.max_press_depth, closed(0, 0.05));
  r.read("reach", l.reach, open_closed(0, 1));
  r.read("state_timeout", l.state_timeout, closed(0.01, 2));
  r.read("max_deviation", l.max_deviation, closed(0.001, 0.1));
  r.finish();
}

void read_camera(const YamlNode& node, CameraModel& cam) {
  MapReader r(node);
  r.read("width", cam.width, 16, 8192);
  r.read("height", cam.height, 16, 8192);
  r.read("fx", cam.fx, open_closed(0, 1e5));
  r.read("fy", cam.fy, open_closed(0, 1e5));
  r.read("cx", cam.cx, closed(0, 8192));
  r.read("cy", cam.cy, closed(0, 8192));
  read_numbers(r, "distortion", cam.distortion, closed(-10, 10));
  std::array<double, 3> position{cam.position[0], cam.position[1], cam.position[2]};
  std::array<double, 3> rotation{cam.rotation[0], cam.rotation[1], cam.rotation[2]};
  read_numbers(r, "position", position, closed(-5, 5));
  read_numbers(r, "rotation", rotation, closed(-7, 7));
  cam.position = {position[0], position[1], position[2]};
  cam.rotation = {rotation[0], rotation[1], rotation[2]};
  r.finish();
  if (const std::string e = validate_camera(cam); !e.empty()) node.fail(e);
}

void read_perception(const YamlNode& node, PerceptionConfig& p) {
  MapReader r(node);
  if (auto n = r.get("camera")) read_camera(*n, p.camera);
  r.read("max_table_rms", p.max_table_rms, open_closed(0, 0.05));
  r.read("settle", p.settle, closed(0, 10));
  r.finish();
}

RobotConfig read_robot_config(const YamlNode& root) {
  RobotConfig c;
  MapReader r(root);
  if (auto n = r.get("table_in_base")) read_table(*n, c.table);
  if (auto n = r.get("perception")) read_perception(*n, c.perception);
  if (auto n = r.get("motion")) read_motion(*n, c.motion);
  if (auto n = r.get("limits")) read_limits(*n, c.limits);
  r.read("host", c.host);
  r.read("script_port", c.script_port, 1, 65535);
  r.read("state_port", c.state_port, 1, 65535);
  r.finish();
  return c;
}

}  // namespace

std::string validate(const RobotConfig& c) {
  const MotionConfig& m = c.motion;
  const SafetyLimits& l = c.limits;
  if (l.z_min >= l.z_max) return "limits.z_min must be below limits.z_max";
  if (m.press_depth > l.max_press_depth) {
    return "motion.press_depth " + format_double(m.press_depth) +
           " m is deeper than limits.max_press_depth " + format_double(l.max_press_depth) + " m";
  }
  if (m.move_speed > l.max_speed || m.drag_speed > l.max_speed) {
    return "motion.move_speed and motion.drag_speed must not exceed limits.max_speed";
  }
  if (m.move_accel > l.max_accel || m.drag_accel > l.max_accel) {
    return "motion.move_accel and motion.drag_accel must not exceed limits.max_accel";
  }
  const auto inside = [](double v, const std::array<double, 2>& r) {
    return v >= r[0] && v <= r[1];
  };
  if (!inside(m.retreat[0], l.box_x) || !inside(m.retreat[1], l.box_y) ||
      m.retreat[2] < l.z_min || m.retreat[2] > l.z_max) {
    return "motion.retreat is outside the workspace box (limits.box_x, box_y, z_min, z_max)";
  }
  if (c.script_port == c.state_port) return "script_port and state_port must differ";
  return "";
}

RobotConfig parse_robot_config(const std::string& text, const std::string& name_for_errors) {
  const YamlNode root = parse_yaml(text, name_for_errors);
  const RobotConfig c = read_robot_config(root);
  if (const std::string e = validate(c); !e.empty()) root.fail(e);
  return c;
}

RobotConfig load_robot_config(const std::string& path) {
  return parse_robot_config(read_text_file(path), path);
}

std::string default_robot_config_path() {
  return repository_root() + "/deploy/config/robot.yaml";
}

}  // namespace flatslide
