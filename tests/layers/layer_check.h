// Checks a source tree's #include "flatslide/..." lines against the layer
// table of docs/layers.md (the rules are stated there).
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace flatslide::layers {

// One "may include" entry: a folder, and when non-empty the only headers
// (file names) of it that may be included.
struct Allowance {
  std::string folder;
  std::set<std::string> headers;
};

// Row key ("common/sim", "actor main") -> allowances; "*" as the only
// allowance's folder allows everything.
using LayerTable = std::map<std::string, std::vector<Allowance>>;

// The table of a layers.md text. Throws std::invalid_argument naming a
// malformed row.
LayerTable parse_layer_table(const std::string& markdown);

// Every violation under `root` (one sentence each, naming file, line and
// header): component folders (common/* and the top-level folders with a
// CMakeLists.txt, but not tests/, docs/, deploy/) missing from the table,
// includes of headers no folder owns, includes the row does not allow.
std::vector<std::string> check_layers(const std::filesystem::path& root, const LayerTable& table);

}  // namespace flatslide::layers
