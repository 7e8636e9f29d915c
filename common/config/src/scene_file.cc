// Scene and suite files: reading with located errors, writing exactly.
#include "flatslide/scene_file.h"

#include <limits>
#include <numbers>

#include "app_config_internal.h"

namespace flatslide {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

TableSpec read_table_spec(const YamlNode& node) {
  MapReader r(node);
  TableSpec table;
  table.size_x = read_double(r.require("size_x"), closed(0.1, 2));  // m
  table.size_y = read_double(r.require("size_y"), closed(0.1, 2));  // m
  table.graspable = read_edge_list(r.require("graspable_edges"));
  r.finish();
  return table;
}

Pose2 read_pose(const YamlNode& node) {
  MapReader r(node);
  Pose2 pose;
  pose.x = read_double(r.require("x"), closed(-2, 2));               // m
  pose.y = read_double(r.require("y"), closed(-2, 2));               // m
  pose.yaw = read_double(r.require("yaw"), closed(-kTwoPi, kTwoPi));  // rad
  r.finish();
  return pose;
}

// One object; its centroid must lie on `table`.
ObjectSpec read_object(const YamlNode& node, const TableSpec& table) {
  MapReader r(node);
  ObjectSpec o;
  o.shape.kind = read_enum(r.require("shape"), kAllShapeKinds, shape_name);
  o.shape.size_a = read_double(r.require("size_a"), closed(0, 1));        // m
  o.shape.size_b = read_double(r.require("size_b"), closed(0, 1));        // m
  o.shape.thickness = read_double(r.require("thickness"), closed(0, 1));  // m
  o.pose = read_pose(r.require("pose"));
  r.read("target", o.target);
  r.read("density", o.density, closed(50, 20000));                        // kg/m^3
  r.finish();
  const std::string bad_shape = validate_shape(o.shape);
  if (!bad_shape.empty()) node.fail("invalid shape: " + bad_shape);
  if (!table.rect().contains({o.pose.x, o.pose.y})) {
    r.fail("pose", "centroid (" + format_double(o.pose.x) + ", " + format_double(o.pose.y) +
                       ") m is off the table");
  }
  return o;
}

void write_object(YAML::Emitter& out, const ObjectSpec& o) {
  out << YAML::BeginMap;
  out << YAML::Key << "shape" << YAML::Value << std::string(shape_name(o.shape.kind));
  out << YAML::Key << "size_a" << YAML::Value;
  emit_double(out, o.shape.size_a);
  out << YAML::Key << "size_b" << YAML::Value;
  emit_double(out, o.shape.size_b);
  out << YAML::Key << "thickness" << YAML::Value;
  emit_double(out, o.shape.thickness);
  out << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "x" << YAML::Value;
  emit_double(out, o.pose.x);
  out << YAML::Key << "y" << YAML::Value;
  emit_double(out, o.pose.y);
  out << YAML::Key << "yaw" << YAML::Value;
  emit_double(out, o.pose.yaw);
  out << YAML::EndMap;
  out << YAML::Key << "target" << YAML::Value << (o.target ? "true" : "false");
  out << YAML::Key << "density" << YAML::Value;
  emit_double(out, o.density);
  out << YAML::EndMap;
}

void write_scene(YAML::Emitter& out, const Scene& scene) {
  out << YAML::BeginMap;
  out << YAML::Key << "table" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "size_x" << YAML::Value;
  emit_double(out, scene.table.size_x);
  out << YAML::Key << "size_y" << YAML::Value;
  emit_double(out, scene.table.size_y);
  out << YAML::Key << "graspable_edges" << YAML::Value;
  emit_edge_list(out, scene.table.graspable);
  out << YAML::EndMap;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const ObjectSpec& o : scene.objects) write_object(out, o);
  out << YAML::EndSeq << YAML::EndMap;
}

Suite read_suite(const YamlNode& root) {
  MapReader r(root);
  Suite suite;
  suite.name = read_string(r.require("suite"));
  if (suite.name.empty()) r.fail("suite", "the suite name must not be empty");
  suite.version = static_cast<int>(
      read_int(r.require("version"), /*lo=*/0, std::numeric_limits<int>::max()));
  suite.seed = read_uint64(r.require("seed"));
  suite.generator = read_string(r.require("generator"));
  for_each_element(r.require("scenes"),
                   [&](const YamlNode& n) { suite.scenes.push_back(read_scene(n)); });
  r.finish();
  return suite;
}

}  // namespace

Scene read_scene(const YamlNode& node) {
  MapReader r(node);
  Scene scene;
  scene.table = read_table_spec(r.require("table"));
  for_each_element(r.require("objects"), [&](const YamlNode& n) {
    scene.objects.push_back(read_object(n, scene.table));
  });
  r.finish();
  return scene;
}

Scene parse_scene(const std::string& yaml_text, const std::string& name_for_errors) {
  return read_scene(parse_yaml(yaml_text, name_for_errors));
}

std::string dump_scene(const Scene& scene) {
  YAML::Emitter out;
  write_scene(out, scene);
  return std::string(out.c_str()) + "\n";
}

Suite parse_suite(const std::string& yaml_text, const std::string& name_for_errors) {
  return read_suite(parse_yaml(yaml_text, name_for_errors));
}

std::string dump_suite(const Suite& suite) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "suite" << YAML::Value << suite.name;
  out << YAML::Key << "version" << YAML::Value << suite.version;
  out << YAML::Key << "seed" << YAML::Value << suite.seed;
  out << YAML::Key << "generator" << YAML::Value << suite.generator;
  out << YAML::Key << "scenes" << YAML::Value << YAML::BeginSeq;
  for (const Scene& scene : suite.scenes) write_scene(out, scene);
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Scene load_scene_file(const std::string& path) {
  return parse_scene(read_text_file(path), path);
}

void save_scene_file(const std::string& path, const Scene& scene) {
  write_text_file(path, dump_scene(scene));
}

Suite load_suite_file(const std::string& path) {
  return parse_suite(read_text_file(path), path);
}

void save_suite_file(const std::string& path, const Suite& suite) {
  write_text_file(path, dump_suite(suite));
}

}  // namespace flatslide
