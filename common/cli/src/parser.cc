// The parser: walks argv once, gives each value to its flag, and writes the
// --help text from the declarations.
#include <cstdio>
#include <exception>
#include <sstream>

#include "flatslide/cli.h"

namespace flatslide::cli {
namespace {

class Switch : public Flag {
 public:
  Switch(std::string name, bool& target, std::string help, bool value)
      : Flag(std::move(name), "", std::move(help), false), target_(&target), value_(value) {}

 private:
  void store(const std::string&) override { *target_ = value_; }
  bool* target_;
  bool value_;
};

class Action : public Flag {
 public:
  Action(std::string name, std::string placeholder, std::string help,
         std::function<void(const std::string&)> action)
      : Flag(std::move(name), std::move(placeholder), std::move(help), true),
        action_(std::move(action)) {}

 private:
  void store(const std::string& text) override { action_(text); }
  std::function<void(const std::string&)> action_;
};

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

// "  HEAD    text", the text from one column on, wrapped at 80 columns and
// at its line breaks.
std::string help_line(std::string head, const std::string& text) {
  constexpr size_t kColumn = 26, kWidth = 80;
  const std::string indent(kColumn, ' ');
  std::string out = "  " + head;
  out += out.size() + 2 <= kColumn ? std::string(kColumn - out.size(), ' ') : "\n" + indent;
  size_t used = kColumn;  // on the current line
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (used > kColumn) out += "\n" + indent, used = kColumn;
    std::stringstream words(line);
    for (std::string word; words >> word;) {
      if (used > kColumn && used + 1 + word.size() > kWidth) out += "\n" + indent, used = kColumn;
      if (used > kColumn) out += ' ', ++used;
      out += word, used += word.size();
    }
  }
  return out + "\n";
}

// "--name PLACEHOLDER   help (one of ...) (default D)".
std::string help_entry(const Flag& f) {
  std::string text = f.help();
  if (!f.choices().empty()) text += " (one of " + join(f.choices()) + ")";
  if (!f.default_text().empty()) text += " (default " + f.default_text() + ")";
  return help_line(f.name() + (f.placeholder().empty() ? "" : " " + f.placeholder()), text);
}

}  // namespace

void Flag::set(const std::string& text) {
  try {
    store(text);
  } catch (const UsageError& e) {
    throw UsageError(name_ + ": " + e.what());
  }
  ++count_;
}

void Flag::check_choice(const std::string& text) const {
  if (choices_.empty()) return;
  for (const std::string& c : choices_) {
    if (c == text) return;
  }
  throw UsageError("'" + text + "' is not one of " + join(choices_));
}

Parser::Parser(std::string program, std::string description)
    : program_(std::move(program)), description_(std::move(description)) {}

Flag& Parser::flag(std::string name, bool& target, std::string help, bool value) {
  return add(std::make_unique<Switch>(std::move(name), target, std::move(help), value));
}

Flag& Parser::action(std::string name, std::string placeholder, std::string help,
                     std::function<void(const std::string&)> action) {
  return add(std::make_unique<Action>(std::move(name), std::move(placeholder), std::move(help),
                                      std::move(action)));
}

Option<std::string>& Parser::positional(std::string name, std::string& target, std::string help) {
  return add(std::make_unique<Option<std::string>>(std::move(name), target, "", std::move(help)));
}

Flag* Parser::find(std::string_view name) const {
  for (const auto& f : flags_) {
    if (f->name() == name) return f.get();
  }
  for (const auto& f : positionals_) {
    if (f->name() == name) return f.get();
  }
  return nullptr;
}

bool Parser::given(std::string_view name) const {
  const Flag* f = find(name);
  return f && f->count() > 0;
}

Parsed Parser::parse(int argc, const char* const* argv) {
  size_t next_positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return Parsed::kHelp;
    if (arg.size() < 2 || arg[0] != '-') {
      if (next_positional == positionals_.size()) {
        throw UsageError("unexpected argument '" + arg + "'");
      }
      positionals_[next_positional++]->set(arg);
      continue;
    }
    const size_t eq = arg.find('=');  // --name=value as well as --name value
    const std::string name = arg.substr(0, eq);
    Flag* f = find(name);
    if (!f) throw UsageError("unknown option '" + name + "'");
    if (!f->takes_value()) {
      if (eq != std::string::npos) throw UsageError(name + " takes no value");
      f->set("");
    } else if (eq != std::string::npos) {
      f->set(arg.substr(eq + 1));
    } else if (i + 1 < argc) {
      f->set(argv[++i]);
    } else {
      throw UsageError(name + " needs a value");
    }
  }
  check_required();
  return Parsed::kRun;
}

void Parser::check_required() const {
  for (const auto* list : {&positionals_, &flags_}) {
    for (const auto& f : *list) {
      if (f->is_required() && f->count() == 0) throw UsageError(f->name() + " is required");
    }
  }
}

std::string Parser::usage() const {
  std::string out = "usage: " + program_ + " [options]";
  for (const auto& p : positionals_) {
    out += " " + (p->is_required() ? p->name() : "[" + p->name() + "]");
  }
  out += "\n\n";
  if (!description_.empty()) out += description_ + "\n\n";
  return out + options_help();
}

std::string Parser::options_help() const {
  std::string out;
  for (const auto& p : positionals_) out += help_entry(*p);
  for (const auto& f : flags_) out += help_entry(*f);
  return out + help_line("-h, --help", "this text");
}

int run_main(Parser& parser, int argc, const char* const* argv, const std::function<int()>& run) {
  const char* name = parser.program().c_str();
  try {
    if (parser.parse(argc, argv) == Parsed::kHelp) {
      std::fputs(parser.usage().c_str(), stdout);
      return 0;
    }
    return run();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", name, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace flatslide::cli
