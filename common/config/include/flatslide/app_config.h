// The whole application config: simulation, task, reward, table and scene
// generation, read from one YAML file (reference: docs/config.md; defaults:
// deploy/config/default.yaml).
//
// YAML sections map 1:1 onto the fields: seed, physics, pusher, workspace,
// primitive (-> sim), task, reward, table, scenes. Every key is optional and
// keeps its struct default when absent; unknown keys, wrong types, values
// out of range and failed cross-field checks throw ConfigError naming
// file, line and dotted key.
#pragma once

#include <cstdint>
#include <string>

#include "flatslide/scene.h"
#include "flatslide/scenegen_config.h"
#include "flatslide/sim_config.h"
#include "flatslide/task.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {

struct AppConfig {
  uint64_t seed = 1;  // base seed of every random stream in a run
  SimConfig sim;
  TaskConfig task;
  RewardConfig reward;
  TableSpec table;
  SceneGenConfig scenes;
};

// The default config file, relative to the repository root.
inline constexpr const char* kDefaultAppConfigPath = "deploy/config/default.yaml";

// Where binaries find the repository: $FLATSLIDE_ROOT when set, otherwise
// the source tree they were built from.
std::string repository_root();
// The default config file as an absolute path (repository_root() + the path
// above): what every binary uses when given no --config.
std::string default_app_config_path();

// Reads and validates the file at `path`. Throws ConfigError.
AppConfig load_app_config(const std::string& path);
// Cross-field checks (after the per-key ranges): primitive.d_min <= d_max,
// pusher.settle_hold <= settle_cap, workspace.reach_margin < reach_radius, a
// non-empty camera region that contains the whole table, at least one
// graspable edge, scenes.*_min <= *_max, and the smallest object fitting on
// the table inside scenes.edge_clearance.
// Reads and validates YAML text; `name_for_errors` stands for the file name
// in error messages. Throws ConfigError.
AppConfig parse_app_config(const std::string& yaml_text, const std::string& name_for_errors);

// The full config, every field, as YAML that parse_app_config reads back to
// an identical struct (doubles written exactly). For recording a run.
std::string dump_app_config(const AppConfig& config);

}  // namespace flatslide
