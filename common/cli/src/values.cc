// Text to typed values and back, strictly: the whole text or an error.
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "flatslide/cli.h"

namespace flatslide::cli {
namespace {

std::string quoted(const std::string& text) { return "'" + text + "'"; }

template <class T>
T parse_integer(const std::string& text) {
  T v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) {
    throw UsageError(quoted(text) + " does not fit in a " +
                     std::to_string(8 * sizeof(T)) + "-bit " +
                     (std::is_signed_v<T> ? "" : "unsigned ") + "integer");
  }
  if (ec != std::errc() || ptr != end || text.empty()) {
    throw UsageError(quoted(text) + (std::is_signed_v<T> ? " is not an integer"
                                                         : " is not a non-negative integer"));
  }
  return v;
}

}  // namespace

template <> int parse_value<int>(const std::string& t) { return parse_integer<int>(t); }
template <> int64_t parse_value<int64_t>(const std::string& t) { return parse_integer<int64_t>(t); }
template <> uint32_t parse_value<uint32_t>(const std::string& t) {
  return parse_integer<uint32_t>(t);
}
template <> uint64_t parse_value<uint64_t>(const std::string& t) {
  return parse_integer<uint64_t>(t);
}

template <> double parse_value<double>(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) throw UsageError(quoted(text) + " is out of range");
  // inf and nan parse, but no flag means them.
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(v)) {
    throw UsageError(quoted(text) + " is not a number");
  }
  return v;
}

template <> bool parse_value<bool>(const std::string& text) {
  if (text == "0" || text == "1") return text == "1";
  throw UsageError(quoted(text) + " is not 0 or 1");
}

template <> std::string parse_value<std::string>(const std::string& text) { return text; }

std::string to_text(int v) { return std::to_string(v); }
std::string to_text(int64_t v) { return std::to_string(v); }
std::string to_text(uint32_t v) { return std::to_string(v); }
std::string to_text(uint64_t v) { return std::to_string(v); }
std::string to_text(bool v) { return v ? "1" : "0"; }
std::string to_text(const std::string& v) { return v; }

std::string to_text(double v) {
  char buf[32];
  // The shortest text that reads back as v, in %g style (0.0003, 1e-05).
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(v);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t first = item.find_first_not_of(' '), last = item.find_last_not_of(' ');
    if (first != std::string::npos) out.push_back(item.substr(first, last + 1 - first));
  }
  return out;
}

namespace detail {
void throw_out_of_range(const std::string& text, const std::string* min, const std::string* max) {
  if (min && max) throw UsageError(quoted(text) + " is not in [" + *min + ", " + *max + "]");
  if (min) throw UsageError(quoted(text) + " is less than " + *min);
  throw UsageError(quoted(text) + " is more than " + (max ? *max : ""));
}
}  // namespace detail

}  // namespace flatslide::cli
