// Writing the app config back as YAML, every field, doubles exact.
#include "app_config_internal.h"

namespace flatslide {

void emit_double(YAML::Emitter& out, double v) { out << format_double(v); }

void emit_edge_list(YAML::Emitter& out, const std::array<bool, 4>& graspable) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Edge edge : kAllEdges) {
    if (graspable[static_cast<int>(edge)]) out << std::string(edge_name(edge));
  }
  out << YAML::EndSeq;
}

namespace {

void put(YAML::Emitter& out, const char* key, double v) {
  out << YAML::Key << key << YAML::Value;
  emit_double(out, v);
}
void put(YAML::Emitter& out, const char* key, int v) {
  out << YAML::Key << key << YAML::Value << v;
}
void put(YAML::Emitter& out, const char* key, bool v) {
  out << YAML::Key << key << YAML::Value << (v ? "true" : "false");
}

void begin(YAML::Emitter& out, const char* section) {
  out << YAML::Key << section << YAML::Value << YAML::BeginMap;
}

void write_physics(YAML::Emitter& out, const PhysicsConfig& c) {
  begin(out, "physics");
  put(out, "timestep", c.timestep);
  put(out, "solver_iterations", c.solver_iterations);
  put(out, "solver_tolerance", c.solver_tolerance);
  put(out, "sleep_far_objects", c.sleep_far_objects);
  put(out, "vertex_table_contacts", c.vertex_table_contacts);
  put(out, "wake_distance", c.wake_distance);
  put(out, "table_friction", c.table_friction);
  put(out, "pad_friction", c.pad_friction);
  put(out, "nconmax", c.nconmax);
  put(out, "njmax", c.njmax);
  out << YAML::EndMap;
}

void write_pusher(YAML::Emitter& out, const PusherConfig& c) {
  begin(out, "pusher");
  put(out, "pad_size", c.pad_size);
  put(out, "pad_height", c.pad_height);
  put(out, "press_force", c.press_force);
  put(out, "drag_speed", c.drag_speed);
  put(out, "drag_accel", c.drag_accel);
  put(out, "kp", c.kp);
  put(out, "damping", c.damping);
  put(out, "hold_time", c.hold_time);
  put(out, "settle_speed", c.settle_speed);
  put(out, "settle_spin", c.settle_spin);
  put(out, "settle_hold", c.settle_hold);
  put(out, "settle_cap", c.settle_cap);
  out << YAML::EndMap;
}

void write_workspace(YAML::Emitter& out, const WorkspaceConfig& c) {
  begin(out, "workspace");
  out << YAML::Key << "robot_base" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  emit_double(out, c.robot_base.x);
  emit_double(out, c.robot_base.y);
  out << YAML::EndSeq;
  put(out, "reach_radius", c.reach_radius);
  put(out, "reach_margin", c.reach_margin);
  out << YAML::Key << "camera_region" << YAML::Value << YAML::Flow << YAML::BeginMap;
  put(out, "x_min", c.camera_region.x_min);
  put(out, "x_max", c.camera_region.x_max);
  put(out, "y_min", c.camera_region.y_min);
  put(out, "y_max", c.camera_region.y_max);
  out << YAML::EndMap << YAML::EndMap;
}

void write_primitive(YAML::Emitter& out, const PrimitiveConfig& c) {
  begin(out, "primitive");
  put(out, "d_min", c.d_min);
  put(out, "d_max", c.d_max);
  put(out, "keep_on_table", c.keep_on_table);
  put(out, "edge_margin", c.edge_margin);
  put(out, "guard_shoved", c.guard_shoved);
  out << YAML::EndMap;
}

void write_task(YAML::Emitter& out, const TaskConfig& task, const RewardConfig& reward) {
  begin(out, "task");
  put(out, "min_overhang_fraction", task.min_overhang_fraction);
  put(out, "com_margin", task.com_margin);
  put(out, "max_steps", task.max_steps);
  out << YAML::EndMap;
  begin(out, "reward");
  put(out, "sparse", reward.sparse);
  put(out, "extra", reward.extra);
  out << YAML::Key << "extra_reading" << YAML::Value
      << std::string(extra_reading_name(reward.extra_reading));
  put(out, "extra_weight", reward.extra_weight);
  put(out, "fall_penalty", reward.fall_penalty);
  put(out, "shaping_weight", reward.shaping_weight);
  put(out, "shaping_cap", reward.shaping_cap);
  out << YAML::EndMap;
}

void write_table(YAML::Emitter& out, const TableSpec& table) {
  begin(out, "table");
  put(out, "size_x", table.size_x);
  put(out, "size_y", table.size_y);
  out << YAML::Key << "graspable_edges" << YAML::Value;
  emit_edge_list(out, table.graspable);
  out << YAML::EndMap;
}

void write_scenes(YAML::Emitter& out, const SceneGenConfig& c) {
  begin(out, "scenes");
  out << YAML::Key << "shapes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (ShapeKind kind : c.shapes) out << std::string(shape_name(kind));
  out << YAML::EndSeq;
  put(out, "size_min", c.size_min);
  put(out, "size_max", c.size_max);
  put(out, "thickness_min", c.thickness_min);
  put(out, "thickness_max", c.thickness_max);
  put(out, "min_gap", c.min_gap);
  put(out, "edge_clearance", c.edge_clearance);
  put(out, "max_attempts", c.max_attempts);
  out << YAML::EndMap;
}

}  // namespace

std::string dump_app_config(const AppConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << config.seed;
  write_physics(out, config.sim.physics);
  write_pusher(out, config.sim.pusher);
  write_workspace(out, config.sim.workspace);
  write_primitive(out, config.sim.primitive);
  write_task(out, config.task, config.reward);
  write_table(out, config.table);
  write_scenes(out, config.scenes);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace flatslide
