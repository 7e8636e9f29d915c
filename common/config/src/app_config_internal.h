// Pieces of the config library shared between its source files.
#pragma once

#include <array>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/scene.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {

// A non-empty list of distinct edge names, e.g. [x_max, y_max], indexed by Edge.
std::array<bool, 4> read_edge_list(const YamlNode& node);
// A non-empty list of distinct shape names.
std::vector<ShapeKind> read_shape_list(const YamlNode& node);
// The cross-field checks listed at parse_app_config; `root` locates errors.
void check_app_config(const AppConfig& config, const YamlNode& root);

// Emits a list of names in flow style: [x_max, y_max].
void emit_edge_list(YAML::Emitter& out, const std::array<bool, 4>& graspable);
// Emits a double exactly (format_double).
void emit_double(YAML::Emitter& out, double v);

}  // namespace flatslide
