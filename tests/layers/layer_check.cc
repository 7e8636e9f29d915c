#include "layer_check.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace flatslide::layers {
namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "common/sim (a.h b.h)" -> {common/sim, {a.h, b.h}}.
Allowance parse_allowance(const std::string& entry, const std::string& row) {
  static const std::regex kEntry(R"(^([A-Za-z0-9_/*]+)\s*(?:\(([^)]*)\))?$)");
  std::smatch m;
  const std::string e = trim(entry);
  if (!std::regex_match(e, m, kEntry)) {
    throw std::invalid_argument("layers.md: row '" + row + "': bad entry '" + e + "'");
  }
  Allowance a{m[1].str(), {}};
  std::istringstream headers(m[2].str());
  for (std::string h; headers >> h;) a.headers.insert(h);
  return a;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_source(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".h" || ext == ".cc";
}

// The component folders of the tree, as table keys.
std::vector<std::string> component_folders(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(root / "common")) {
    if (e.is_directory()) out.push_back("common/" + e.path().filename().string());
  }
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name == "common" || name == "tests" || name == "docs" ||
        name == "deploy" || name.front() == '.' || name.rfind("build", 0) == 0) {
      continue;
    }
    if (fs::exists(e.path() / "CMakeLists.txt")) out.push_back(name);
  }
  return out;
}

// "flatslide/x.h" -> the folder whose include/ holds it.
std::map<std::string, std::string> header_owners(const fs::path& root,
                                                 const std::vector<std::string>& folders) {
  std::map<std::string, std::string> owners;
  for (const std::string& f : folders) {
    const fs::path inc = root / f / "include";
    if (!fs::is_directory(inc)) continue;
    for (const auto& e : fs::recursive_directory_iterator(inc)) {
      if (e.is_regular_file()) owners[fs::relative(e.path(), inc).generic_string()] = f;
    }
  }
  return owners;
}

bool allowed(const std::vector<Allowance>& row, const std::string& owner,
             const std::string& header) {
  const std::string file = fs::path(header).filename().string();
  for (const Allowance& a : row) {
    if (a.folder == "*") return true;
    if (a.folder == owner && (a.headers.empty() || a.headers.count(file) > 0)) return true;
  }
  return false;
}

void check_file(const fs::path& root, const fs::path& file, const std::string& folder,
                const std::string& key, const std::vector<Allowance>& row,
                const std::map<std::string, std::string>& owners,
                std::vector<std::string>& out) {
  static const std::regex kInclude(R"(^\s*#\s*include\s+"(flatslide/[^"]+)\")");
  std::istringstream in(read_file(file));
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::smatch m;
    if (!std::regex_search(line, m, kInclude)) continue;
    const std::string header = m[1].str();
    const std::string where = fs::relative(file, root).generic_string() + ":" +
                              std::to_string(line_no) + ": " + header;
    // The generated message types (fastddsgen, protoc) belong to idl/.
    const auto it = owners.find(header);
    const std::string owner =
        header.rfind("flatslide/idl/", 0) == 0 ? "idl" : (it == owners.end() ? "" : it->second);
    if (owner.empty()) {
      out.push_back(where + ": no folder's include/ holds this header");
    } else if (owner != folder && !allowed(row, owner, header)) {
      out.push_back(where + ": " + key + " may not include " + owner +
                    " (docs/layers.md)");
    }
  }
}

}  // namespace

LayerTable parse_layer_table(const std::string& markdown) {
  static const std::regex kRow(R"(^\|([^|]*)\|([^|]*)\|\s*$)");
  LayerTable table;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, kRow)) continue;
    const std::string key = trim(m[1].str());
    if (key == "folder" || key.rfind("---", 0) == 0) continue;  // header, separator
    std::vector<Allowance>& row = table[key];
    std::istringstream cell(m[2].str());
    for (std::string entry; std::getline(cell, entry, ',');) {
      if (!trim(entry).empty()) row.push_back(parse_allowance(entry, key));
    }
  }
  if (table.empty()) throw std::invalid_argument("layers.md: no table rows");
  return table;
}

std::vector<std::string> check_layers(const fs::path& root, const LayerTable& table) {
  std::vector<std::string> out;
  const std::vector<std::string> folders = component_folders(root);
  const auto owners = header_owners(root, folders);
  for (const std::string& folder : folders) {
    const auto row = table.find(folder);
    if (row == table.end()) {
      out.push_back(folder + ": not in the layer table (docs/layers.md)");
      continue;
    }
    const auto main_row = table.find(folder + " main");
    for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
      if (!e.is_regular_file() || !is_source(e.path())) continue;
      const bool is_main = main_row != table.end() &&
                           fs::relative(e.path(), root / folder).generic_string() == "src/main.cc";
      const auto& use = is_main ? *main_row : *row;
      check_file(root, e.path(), folder, use.first, use.second, owners, out);
    }
  }
  return out;
}

}  // namespace flatslide::layers
