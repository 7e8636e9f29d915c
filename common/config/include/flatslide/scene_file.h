// Scene and suite files: YAML for one scene, or a named, versioned list of
// scenes (a test suite). Format reference: docs/config.md, "Scene files".
//
//   table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
//   objects:
//     - shape: rectangle          # shape_name() of scene.h
//       size_a: 0.06              # m
//       size_b: 0.05              # m
//       thickness: 0.015          # m
//       pose: {x: 0.02, y: -0.01, yaw: 0.3}   # m, m, rad; table frame
//       target: true              # optional, default false
//       density: 700.0            # kg/m^3, optional, default 700
//
// A suite file holds `suite: NAME`, `version: INT`, `seed: INT`,
// `generator: STRING` and `scenes:`, a list of scenes as above.
//
// Errors throw ConfigError naming file, line and key, e.g.
// "suite.yaml:40: scenes[3].objects[1].shape: unknown name 'squre'; ...".
// Writing then reading gives back identical scenes, bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "flatslide/scene.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {

struct Suite {
  std::string name;        // e.g. "challenging_v1"; must be non-empty
  int version = 1;         // format/content version of the suite, >= 0
  uint64_t seed = 0;       // generator seed the scenes came from
  std::string generator;   // what produced the scenes, free text
  std::vector<Scene> scenes;
};

// Files. Each throws ConfigError (unreadable file, bad YAML, bad value).
Scene load_scene_file(const std::string& path);
void save_scene_file(const std::string& path, const Scene& scene);
Suite load_suite_file(const std::string& path);
void save_suite_file(const std::string& path, const Suite& suite);

// The same on text; `name_for_errors` stands for the file name in errors.
Scene parse_scene(const std::string& yaml_text, const std::string& name_for_errors);
std::string dump_scene(const Scene& scene);
Suite parse_suite(const std::string& yaml_text, const std::string& name_for_errors);
std::string dump_suite(const Suite& suite);

// One scene from a YAML mapping (e.g. an element of a suite's list).
Scene read_scene(const YamlNode& node);

}  // namespace flatslide
