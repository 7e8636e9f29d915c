// A small layer on yaml-cpp for reading typed config structs field by field.
//
// Every error is a ConfigError whose message reads
//   FILE:LINE: KEY: what is wrong
// e.g. "deploy/config/default.yaml:12: physics.timestep: 0.5 is out of range
// [0.0005, 0.01]". LINE is 1-based; KEY is the full dotted key with list
// indices, e.g. "scenes[3].objects[1].shape".
//
// Typical section reader:
//   void read_physics(const YamlNode& node, PhysicsConfig& c) {
//     MapReader r(node);
//     r.read("timestep", c.timestep, closed(0.0005, 0.01));
//     r.read("nconmax", c.nconmax, /*lo=*/10, /*hi=*/10000);
//     r.finish();  // rejects keys that were not read, suggesting the nearest
//   }
// A key that is absent leaves its field at the struct's default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flatslide {

// A bad config or data file: the message names file, line, key and value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An allowed interval for a number; each end open or closed.
struct Range {
  double lo = 0;
  double hi = 0;
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;  // false for NaN
  std::string str() const;        // "[0.0005, 0.01]", "(0, 0.3]"
};
inline Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }

// A YAML node and where it came from, for error messages.
struct YamlNode {
  YamlNode() = default;
  YamlNode(YAML::Node node_in, std::string file_in, std::string key_in, int line_in)
      : node(node_in), file(std::move(file_in)), key(std::move(key_in)), line(line_in) {}
  YamlNode(const YamlNode&) = default;
  // yaml-cpp's Node::operator= overwrites the node referred to (the tree);
  // this one rebinds, as a value type should.
  YamlNode& operator=(const YamlNode& other) {
    node.reset(other.node);
    file = other.file;
    key = other.key;
    line = other.line;
    return *this;
  }

  YAML::Node node;
  std::string file;  // name used in errors (usually the path)
  std::string key;   // full dotted key; "" for the document root
  int line = 0;      // 1-based line of the node; 0 when unknown

  // The child's key: "a.b" for a mapping entry, "a[3]" for a list element.
  std::string child_key(std::string_view name) const;
  std::string element_key(size_t index) const;
  // Throws ConfigError "file:line: key: what".
  [[noreturn]] void fail(std::string_view what) const;
  // What the node holds, for "expected X, got Y": "a mapping", "'abc'".
  std::string describe() const;
};

// Formats "file:line: key: what" (parts that are unknown are left out).
std::string config_message(std::string_view file, int line, std::string_view key,
                           std::string_view what);

// Parses YAML text; a syntax error becomes a ConfigError with file and line.
YamlNode parse_yaml(const std::string& text, const std::string& name_for_errors);
// The whole file; throws ConfigError naming the path when it cannot be read.
std::string read_text_file(const std::string& path);
// Writes (replaces) the file; throws ConfigError naming the path on failure.
void write_text_file(const std::string& path, const std::string& text);

// The node at a dotted key of nested mappings below `root` ("a.b.c"), for
// locating errors found after parsing. When the key is absent, the deepest
// ancestor present gives the line. The result's key is `dotted`.
YamlNode find_path(const YamlNode& root, std::string_view dotted);

// Scalars. Each throws ConfigError for a wrong type or a value out of range.
double read_double(const YamlNode& n, const Range& range);
int64_t read_int(const YamlNode& n, int64_t lo, int64_t hi);
uint64_t read_uint64(const YamlNode& n);
bool read_bool(const YamlNode& n);  // true/false (also yes/no, on/off)
std::string read_string(const YamlNode& n);
// A name that must be one of `names` (listed in the error); returns its index.
size_t read_name(const YamlNode& n, const std::vector<std::string_view>& names);

// An enum written by name: `all` lists the values, `name_of` names one.
template <class E, size_t N>
E read_enum(const YamlNode& n, const std::array<E, N>& all, std::string_view (*name_of)(E)) {
  std::vector<std::string_view> names;
  for (E e : all) names.push_back(name_of(e));
  return all[read_name(n, names)];
}

// Calls `read` on each element of a list (keys "key[i]"). A null node is an
// empty list; any other non-list is an error.
void for_each_element(const YamlNode& list, const std::function<void(const YamlNode&)>& read);
// The element count of a list node (after checking it is a list).
size_t list_size(const YamlNode& list);

// The candidate closest to `word` when it is a likely typo of it, else "".
std::string nearest_name(std::string_view word, const std::vector<std::string_view>& candidates);

// Reads one mapping. Each get/read names a key as allowed; finish() then
// rejects any other key present. A null node (e.g. "physics:" with nothing
// under it) reads as an empty mapping. Duplicate keys are rejected.
class MapReader {
 public:
  explicit MapReader(YamlNode map);

  const YamlNode& node() const { return map_; }
  // The child at `key`, or nullopt when absent.
  std::optional<YamlNode> get(std::string_view key);
  // The child at `key`; throws ConfigError naming the key when absent.
  YamlNode require(std::string_view key);
  // Optional fields: an absent key keeps `field` unchanged.
  void read(std::string_view key, double& field, const Range& range);
  void read(std::string_view key, int& field, int lo, int hi);
  void read(std::string_view key, uint64_t& field);
  void read(std::string_view key, bool& field);
  void read(std::string_view key, std::string& field);
  // Error at the child `key` when present, else at the mapping itself.
  [[noreturn]] void fail(std::string_view key, std::string_view what) const;
  // Throws for the first key never asked for, listing the allowed keys.
  void finish() const;

 private:
  struct Entry {
    std::string name;
    YamlNode value;
    int key_line = 0;
  };
  const Entry* find(std::string_view key) const;

  YamlNode map_;
  std::vector<Entry> entries_;
  std::vector<std::string> allowed_;
};

// Shortest text that reads back as exactly `v` (std::to_chars), always with
// a '.' or exponent so YAML readers see a float: 0.1 -> "0.1", 5 -> "5.0".
std::string format_double(double v);

}  // namespace flatslide
