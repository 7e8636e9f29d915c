// MapReader: one YAML mapping read field by field, rejecting unknown keys.
#include <algorithm>

#include "flatslide/yaml_fields.h"

namespace flatslide {

MapReader::MapReader(YamlNode map) : map_(std::move(map)) {
  if (map_.node.IsNull()) return;  // "section:" with nothing under it
  if (!map_.node.IsMap()) map_.fail("expected a mapping, got " + map_.describe());
  for (const auto& kv : map_.node) {
    const int key_line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar()) {
      throw ConfigError(config_message(map_.file, key_line, map_.key, "keys must be plain names"));
    }
    const std::string name = kv.first.Scalar();
    // Errors point at the line of the key (for a block mapping or list
    // value, its own node starts a line later).
    YamlNode value{kv.second, map_.file, map_.child_key(name), key_line};
    if (find(name) != nullptr) {
      throw ConfigError(config_message(map_.file, key_line, value.key, "duplicate key"));
    }
    entries_.push_back({name, std::move(value), key_line});
  }
}

const MapReader::Entry* MapReader::find(std::string_view key) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.name == key; });
  return it == entries_.end() ? nullptr : &*it;
}

std::optional<YamlNode> MapReader::get(std::string_view key) {
  if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
    allowed_.emplace_back(key);
  }
  const Entry* entry = find(key);
  if (entry == nullptr) return std::nullopt;
  return entry->value;
}

YamlNode MapReader::require(std::string_view key) {
  std::optional<YamlNode> child = get(key);
  if (!child) {
    throw ConfigError(config_message(map_.file, map_.line, map_.child_key(key),
                                     "missing (this key is required)"));
  }
  return *child;
}

void MapReader::read(std::string_view key, double& field, const Range& range) {
  if (auto child = get(key)) field = read_double(*child, range);
}

void MapReader::read(std::string_view key, int& field, int lo, int hi) {
  if (auto child = get(key)) field = static_cast<int>(read_int(*child, lo, hi));
}

void MapReader::read(std::string_view key, uint64_t& field) {
  if (auto child = get(key)) field = read_uint64(*child);
}

void MapReader::read(std::string_view key, bool& field) {
  if (auto child = get(key)) field = read_bool(*child);
}

void MapReader::read(std::string_view key, std::string& field) {
  if (auto child = get(key)) field = read_string(*child);
}

void MapReader::fail(std::string_view key, std::string_view what) const {
  const Entry* entry = find(key);
  if (entry != nullptr) entry->value.fail(what);
  throw ConfigError(config_message(map_.file, map_.line, map_.child_key(key), what));
}

void MapReader::finish() const {
  for (const Entry& entry : entries_) {
    if (std::find(allowed_.begin(), allowed_.end(), entry.name) != allowed_.end()) continue;
    const std::vector<std::string_view> names(allowed_.begin(), allowed_.end());
    std::string what = "unknown key '" + entry.name + "'; allowed keys: ";
    for (size_t i = 0; i < names.size(); ++i) what += (i ? ", " : "") + std::string(names[i]);
    const std::string near = nearest_name(entry.name, names);
    if (!near.empty()) what += "; did you mean '" + near + "'?";
    throw ConfigError(config_message(map_.file, entry.key_line, entry.value.key, what));
  }
}

}  // namespace flatslide
