// Scalars, lists, files and messages of the YAML reading layer.
#include "flatslide/yaml_fields.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace flatslide {

namespace {

// The scalar text of `n`, or an error naming what was found instead.
const std::string& scalar_text(const YamlNode& n, std::string_view expected) {
  if (!n.node.IsScalar()) n.fail("expected " + std::string(expected) + ", got " + n.describe());
  return n.node.Scalar();
}

// Parses all of `text` as T with std::from_chars (locale-independent, exact).
template <class T>
bool parse_number(std::string_view text, T& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool Range::contains(double v) const {
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;  // both false for NaN
}

std::string Range::str() const {
  return (lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
         (hi_open ? ")" : "]");
}

std::string YamlNode::child_key(std::string_view name) const {
  return key.empty() ? std::string(name) : key + "." + std::string(name);
}

std::string YamlNode::element_key(size_t index) const {
  return key + "[" + std::to_string(index) + "]";
}

void YamlNode::fail(std::string_view what) const {
  throw ConfigError(config_message(file, line, key, what));
}

std::string YamlNode::describe() const {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  return "'" + node.Scalar() + "'";
}

std::string config_message(std::string_view file, int line, std::string_view key,
                           std::string_view what) {
  std::string out(file);
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += std::string(key) + ": ";
  return out + std::string(what);
}

YamlNode parse_yaml(const std::string& text, const std::string& name_for_errors) {
  try {
    YAML::Node root = YAML::Load(text);
    return YamlNode{root, name_for_errors, "", root.Mark().line + 1};
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    throw ConfigError(config_message(name_for_errors, line, "", "YAML syntax error: " + e.msg));
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read file");
  return text.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ConfigError(path + ": cannot create file: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw ConfigError(path + ": cannot write file");
}

YamlNode find_path(const YamlNode& root, std::string_view dotted) {
  YamlNode found{root.node, root.file, std::string(dotted), root.line};
  size_t begin = 0;
  while (begin <= dotted.size() && found.node.IsMap()) {
    const size_t end = std::min(dotted.find('.', begin), dotted.size());
    const std::string_view name = dotted.substr(begin, end - begin);
    const auto it = std::find_if(found.node.begin(), found.node.end(), [&](const auto& kv) {
      return kv.first.IsScalar() && kv.first.Scalar() == name;
    });
    if (it == found.node.end()) break;
    found.line = it->first.Mark().line + 1;  // the key's line, as MapReader reports
    found.node.reset(it->second);
    begin = end + 1;
  }
  return found;
}

double read_double(const YamlNode& n, const Range& range) {
  const std::string& text = scalar_text(n, "a number");
  double v = 0;
  if (!parse_number(text, v)) n.fail("expected a number, got " + n.describe());
  if (!range.contains(v)) n.fail(text + " is out of range " + range.str());
  return v;
}

int64_t read_int(const YamlNode& n, int64_t lo, int64_t hi) {
  const std::string& text = scalar_text(n, "an integer");
  int64_t v = 0;
  if (!parse_number(text, v)) n.fail("expected an integer, got " + n.describe());
  if (v < lo || v > hi) {
    n.fail(text + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

uint64_t read_uint64(const YamlNode& n) {
  const std::string& text = scalar_text(n, "an unsigned integer");
  uint64_t v = 0;
  if (!parse_number(text, v)) n.fail("expected an unsigned integer, got " + n.describe());
  return v;
}

bool read_bool(const YamlNode& n) {
  scalar_text(n, "true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(n.node, v)) n.fail("expected true or false, got " + n.describe());
  return v;
}

std::string read_string(const YamlNode& n) { return scalar_text(n, "a string"); }

size_t read_name(const YamlNode& n, const std::vector<std::string_view>& names) {
  const std::string& text = scalar_text(n, "a name");
  const auto it = std::find(names.begin(), names.end(), text);
  if (it != names.end()) return static_cast<size_t>(it - names.begin());
  std::string what = "unknown name '" + text + "'; allowed: " + join(names);
  const std::string near = nearest_name(text, names);
  if (!near.empty()) what += "; did you mean '" + near + "'?";
  n.fail(what);
}

void for_each_element(const YamlNode& list, const std::function<void(const YamlNode&)>& read) {
  const size_t count = list_size(list);
  for (size_t i = 0; i < count; ++i) {
    const YAML::Node element = list.node[i];
    read(YamlNode{element, list.file, list.element_key(i), element.Mark().line + 1});
  }
}

size_t list_size(const YamlNode& list) {
  if (list.node.IsNull()) return 0;
  if (!list.node.IsSequence()) list.fail("expected a list, got " + list.describe());
  return list.node.size();
}

std::string nearest_name(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string best;
  size_t best_distance = std::max<size_t>(1, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string format_double(double v) {
  // Fixed notation in Python repr's range, scientific outside it; both the
  // shortest digits that read back exactly.
  const double magnitude = std::fabs(v);
  const bool fixed = v == 0 || (magnitude >= 1e-4 && magnitude < 1e16);
  std::array<char, 400> buf{};
  const auto result =
      std::to_chars(buf.data(), buf.data() + buf.size(), v,
                    fixed ? std::chars_format::fixed : std::chars_format::scientific);
  std::string text(buf.data(), result.ptr);
  if (text.find_first_of("in") != std::string::npos) return text;  // inf, nan
  const size_t mantissa_end = std::min(text.find('e'), text.size());
  if (text.find('.') == std::string::npos) text.insert(mantissa_end, ".0");
  return text;
}

}  // namespace flatslide
