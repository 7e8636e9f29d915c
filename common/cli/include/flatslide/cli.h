// The command line of every program: typed flags bound to variables, checked
// values (a bad one is an error naming the flag and the value), a --help text
// generated from the declarations, and the shared main() (run_main).
//
//   cli::Parser p("evaluate", "Greedy episodes of a trained agent ...");
//   p.option("--episodes", a.episodes, "N", "scenes per suite, 0 = all").min(0);
//   p.option("--algo", a.algo, "NAME", "the agent").one_of({"ours", "pdqn"});
//   p.flag("--resume", a.resume, "continue from the checkpoint");
//   return cli::run_main(p, argc, argv, [&] { return run(a); });
//
// Values: int, int64_t, uint32_t, uint64_t, double, std::string, bool ("0" or
// "1"), std::optional of one of these (unset unless given) and std::vector of
// one (a comma-separated list; the first occurrence replaces the default,
// later ones append). A repeated scalar flag keeps its last value.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace flatslide::cli {

// A bad command line (status 2). Value errors say what is wrong with the
// value; the parser puts the flag's name in front.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Text to value, whole text or UsageError ("'12x' is not an integer").
template <class T> T parse_value(const std::string& text);
template <> int parse_value<int>(const std::string& text);
template <> int64_t parse_value<int64_t>(const std::string& text);
template <> uint32_t parse_value<uint32_t>(const std::string& text);
template <> uint64_t parse_value<uint64_t>(const std::string& text);
template <> double parse_value<double>(const std::string& text);
template <> bool parse_value<bool>(const std::string& text);
template <> std::string parse_value<std::string>(const std::string& text);

// Value to the text --help shows as its default.
std::string to_text(int v);
std::string to_text(int64_t v);
std::string to_text(uint32_t v);
std::string to_text(uint64_t v);
std::string to_text(double v);
std::string to_text(bool v);
std::string to_text(const std::string& v);

// The non-empty items of "a, b,,c", spaces around them dropped.
std::vector<std::string> split_list(const std::string& text);

template <class T> std::vector<T> parse_list(const std::string& text) {
  std::vector<T> out;
  for (const std::string& item : split_list(text)) out.push_back(parse_value<T>(item));
  return out;
}

// One declared flag or positional argument, whatever its type.
class Flag {
 public:
  Flag(std::string name, std::string placeholder, std::string help, bool takes_value)
      : name_(std::move(name)), placeholder_(std::move(placeholder)), help_(std::move(help)),
        takes_value_(takes_value) {}
  virtual ~Flag() = default;

  // Stores the value (ignored by switches); UsageError when it is bad.
  void set(const std::string& text);
  const std::string& name() const { return name_; }
  const std::string& placeholder() const { return placeholder_; }
  const std::string& help() const { return help_; }
  const std::string& default_text() const { return default_text_; }
  const std::vector<std::string>& choices() const { return choices_; }
  bool takes_value() const { return takes_value_; }
  bool is_required() const { return required_; }
  int count() const { return count_; }
  // What --help says when the default is not the variable's value
  // ("the config's").
  Flag& shows_default(std::string text) { return default_text_ = std::move(text), *this; }

 protected:
  virtual void store(const std::string& text) = 0;
  void check_choice(const std::string& text) const;

  std::string name_, placeholder_, help_, default_text_;
  std::vector<std::string> choices_;
  bool takes_value_, required_ = false;
  int count_ = 0;  // how often given
};

namespace detail {
template <class T> struct Element { using type = T; };
template <class T> struct Element<std::optional<T>> { using type = T; };
template <class T> struct Element<std::vector<T>> { using type = T; };
template <class T> constexpr bool kIsVector = false;
template <class T> constexpr bool kIsVector<std::vector<T>> = true;
template <class T> constexpr bool kIsOptional = false;
template <class T> constexpr bool kIsOptional<std::optional<T>> = true;
[[noreturn]] void throw_out_of_range(const std::string& text, const std::string* min,
                                     const std::string* max);
}  // namespace detail

// A flag bound to a variable of type T.
template <class T>
class Option : public Flag {
 public:
  using Value = typename detail::Element<T>::type;

  Option(std::string name, T& target, std::string placeholder, std::string help)
      : Flag(std::move(name), std::move(placeholder), std::move(help), true), target_(&target) {
    if constexpr (detail::kIsVector<T>) {
      for (const Value& v : target) {
        if (!default_text_.empty()) default_text_ += ',';
        default_text_ += to_text(v);
      }
    } else if constexpr (detail::kIsOptional<T>) {
      if (target) default_text_ = to_text(*target);
    } else {
      default_text_ = to_text(target);
    }
  }
  Option& min(Value v) { return min_ = v, *this; }
  Option& max(Value v) { return max_ = v, *this; }
  Option& range(Value lo, Value hi) { return min(lo).max(hi); }
  Option& one_of(std::vector<std::string> choices) { return choices_ = std::move(choices), *this; }
  Option& required() { return required_ = true, *this; }
  Option& shows_default(std::string text) { return Flag::shows_default(std::move(text)), *this; }

 private:
  void store(const std::string& text) override {
    if constexpr (detail::kIsVector<T>) {
      if (count_ == 0) target_->clear();
      for (const std::string& item : split_list(text)) target_->push_back(convert(item));
    } else {
      *target_ = convert(text);
    }
  }
  Value convert(const std::string& text) const {
    check_choice(text);
    const Value v = parse_value<Value>(text);
    if constexpr (std::is_arithmetic_v<Value> && !std::is_same_v<Value, bool>) {
      if ((min_ && v < *min_) || (max_ && v > *max_)) {
        const std::string lo = min_ ? to_text(*min_) : "", hi = max_ ? to_text(*max_) : "";
        detail::throw_out_of_range(text, min_ ? &lo : nullptr, max_ ? &hi : nullptr);
      }
    }
    return v;
  }

  T* target_;
  std::optional<Value> min_, max_;
};

enum class Parsed { kRun, kHelp };

class Parser {
 public:
  // `description`: the text --help prints after the usage line.
  Parser(std::string program, std::string description);

  template <class T>
  Option<T>& option(std::string name, T& target, std::string placeholder, std::string help) {
    return add(std::make_unique<Option<T>>(std::move(name), target, std::move(placeholder),
                                           std::move(help)));
  }
  // A switch without a value: given, it sets `target` to `value`.
  Flag& flag(std::string name, bool& target, std::string help, bool value = true);
  // A flag whose value `action` takes (UsageError when it is bad).
  Flag& action(std::string name, std::string placeholder, std::string help,
               std::function<void(const std::string&)> action);
  // The next argument that is not a flag, in declaration order.
  Option<std::string>& positional(std::string name, std::string& target, std::string help);

  // Stores every value; kHelp at --help or -h (what comes after is not
  // read). UsageError on a bad command line.
  Parsed parse(int argc, const char* const* argv);
  bool given(std::string_view name) const;
  const std::string& program() const { return program_; }
  // "usage: NAME [options] ARGS", the description and options_help().
  std::string usage() const;
  // One line (or more) per flag: name, placeholder, help, default.
  std::string options_help() const;

 private:
  template <class T> T& add(std::unique_ptr<T> flag) {
    T& ref = *flag;
    (ref.name().starts_with("-") ? flags_ : positionals_).push_back(std::move(flag));
    return ref;
  }
  Flag* find(std::string_view name) const;
  void check_required() const;

  std::string program_, description_;
  std::vector<std::unique_ptr<Flag>> flags_, positionals_;
};

// The shared main(): parses (--help: usage on stdout, status 0; a bad command
// line: "NAME: why (see --help)" on stderr, status 2), then returns run()'s
// status; an exception from run becomes "NAME: message" and status 1 (a
// UsageError, status 2).
int run_main(Parser& parser, int argc, const char* const* argv, const std::function<int()>& run);

}  // namespace flatslide::cli
