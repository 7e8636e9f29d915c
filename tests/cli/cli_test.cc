// The command-line parser: every value type's good and bad values, the
// errors of a bad command line, --help, repeated flags, positionals and the
// exit statuses of run_main.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flatslide/cli.h"

namespace flatslide::cli {
namespace {

// Parses `args` (after the program name); "" or the UsageError's message.
std::string parse(Parser& p, std::vector<std::string> args) {
  std::vector<const char*> argv = {"prog"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    p.parse(static_cast<int>(argv.size()), argv.data());
    return "";
  } catch (const UsageError& e) {
    return e.what();
  }
}

// "--x TEXT" into a fresh variable of type T; the error or "" and the value.
template <class T>
std::pair<std::string, T> parse_as(const std::string& text) {
  T v{};
  Parser p("prog", "");
  p.option("--x", v, "V", "a value");
  const std::string error = parse(p, {"--x", text});
  return {error, v};
}

template <class T>
struct Good {
  std::string text;
  T value;
};

struct Bad {
  std::string text;
  std::string error;  // the whole message
};

template <class T>
void expect_good(const std::vector<Good<T>>& cases) {
  for (const auto& c : cases) {
    const auto [error, v] = parse_as<T>(c.text);
    EXPECT_EQ(error, "") << c.text;
    EXPECT_EQ(v, c.value) << c.text;
  }
}

template <class T>
void expect_bad(const std::vector<Bad>& cases) {
  for (const auto& c : cases) EXPECT_EQ(parse_as<T>(c.text).first, c.error) << c.text;
}

TEST(CliValues, Int) {
  expect_good<int>(
      {{"0", 0}, {"-7", -7}, {"42", 42}, {"2147483647", INT_MAX}, {"-2147483648", INT_MIN}});
  expect_bad<int>({{"abc", "--x: 'abc' is not an integer"},
                   {"12x", "--x: '12x' is not an integer"},
                   {"1.5", "--x: '1.5' is not an integer"},
                   {"", "--x: '' is not an integer"},
                   {" 1", "--x: ' 1' is not an integer"},
                   {"+1", "--x: '+1' is not an integer"},
                   {"2147483648", "--x: '2147483648' does not fit in a 32-bit integer"}});
}

TEST(CliValues, Int64) {
  expect_good<int64_t>({{"-1", -1}, {"9223372036854775807", INT64_MAX}});
  expect_bad<int64_t>({{"9223372036854775808",
                        "--x: '9223372036854775808' does not fit in a 64-bit integer"},
                       {"5e3", "--x: '5e3' is not an integer"}});
}

TEST(CliValues, Uint32) {
  expect_good<uint32_t>({{"0", 0u}, {"4294967295", UINT32_MAX}});
  expect_bad<uint32_t>({{"-1", "--x: '-1' is not a non-negative integer"},
                        {"abc", "--x: 'abc' is not a non-negative integer"},
                        {"4294967296",
                         "--x: '4294967296' does not fit in a 32-bit unsigned integer"}});
}

TEST(CliValues, Uint64) {
  expect_good<uint64_t>({{"1", 1u}, {"18446744073709551615", UINT64_MAX}});
  expect_bad<uint64_t>({{"-3", "--x: '-3' is not a non-negative integer"},
                        {"18446744073709551616",
                         "--x: '18446744073709551616' does not fit in a 64-bit unsigned integer"}});
}

TEST(CliValues, Double) {
  expect_good<double>({{"0.5", 0.5}, {"-3e-4", -3e-4}, {"1200", 1200.0}, {"7", 7.0}});
  expect_bad<double>({{"abc", "--x: 'abc' is not a number"},
                      {"1.5x", "--x: '1.5x' is not a number"},
                      {"nan", "--x: 'nan' is not a number"},
                      {"inf", "--x: 'inf' is not a number"},
                      {"", "--x: '' is not a number"},
                      {"1e999", "--x: '1e999' is out of range"}});
}

TEST(CliValues, BoolTakesZeroOrOne) {
  expect_good<bool>({{"0", false}, {"1", true}});
  expect_bad<bool>({{"yes", "--x: 'yes' is not 0 or 1"},
                    {"true", "--x: 'true' is not 0 or 1"},
                    {"2", "--x: '2' is not 0 or 1"}});
}

TEST(CliValues, StringTakesAnyTextEvenADash) {
  expect_good<std::string>({{"a b", "a b"}, {"-5", "-5"}, {"", ""}, {"--y", "--y"}});
}

TEST(CliValues, OptionalIsUnsetUnlessGiven) {
  std::optional<double> v;
  Parser p("prog", "");
  p.option("--x", v, "V", "");
  EXPECT_EQ(parse(p, {}), "");
  EXPECT_FALSE(v.has_value());
  EXPECT_EQ(parse(p, {"--x", "2.5"}), "");
  EXPECT_EQ(v, 2.5);
  EXPECT_EQ(parse(p, {"--x", "q"}), "--x: 'q' is not a number");
}

TEST(CliLists, CommaListReplacesTheDefault) {
  std::vector<std::string> suites = {"r3", "c3"};
  Parser p("prog", "");
  p.option("--suites", suites, "LIST", "");
  EXPECT_EQ(parse(p, {"--suites", "r6,, c6 ,"}), "");
  EXPECT_EQ(suites, (std::vector<std::string>{"r6", "c6"}));
  EXPECT_EQ(split_list("ours, pdqn,  ,qtd3"), (std::vector<std::string>{"ours", "pdqn", "qtd3"}));
}

TEST(CliLists, RepeatedListFlagAppends) {
  std::vector<int> fallen;
  Parser p("prog", "");
  p.option("--fallen", fallen, "I", "").min(0);
  EXPECT_EQ(parse(p, {"--fallen", "1", "--fallen", "4,5"}), "");
  EXPECT_EQ(fallen, (std::vector<int>{1, 4, 5}));
  EXPECT_EQ(parse(p, {"--fallen", "1,x"}), "--fallen: 'x' is not an integer");
  EXPECT_EQ(parse(p, {"--fallen", "-1"}), "--fallen: '-1' is less than 0");
}

TEST(CliErrors, Table) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--nope"}, "unknown option '--nope'"},
      {{"--nope=1"}, "unknown option '--nope'"},
      {{"-x"}, "unknown option '-x'"},
      {{"--n"}, "--n needs a value"},
      {{"--on=1"}, "--on takes no value"},
      {{"stray"}, "unexpected argument 'stray'"},
      {{"--n", "3", "--n"}, "--n needs a value"},
  };
  for (const auto& [args, error] : cases) {
    int n = 0;
    bool on = false;
    Parser p("prog", "");
    p.option("--n", n, "N", "");
    p.flag("--on", on, "");
    EXPECT_EQ(parse(p, args), error) << args[0];
  }
}

TEST(CliRange, Table) {
  struct Case {
    std::string text, error;
  };
  const std::vector<Case> cases = {
      {"1", ""}, {"64", ""}, {"0", "--threads: '0' is not in [1, 64]"},
      {"65", "--threads: '65' is not in [1, 64]"}, {"-5", "--threads: '-5' is not in [1, 64]"}};
  for (const Case& c : cases) {
    int threads = 2;
    Parser p("prog", "");
    p.option("--threads", threads, "N", "").range(1, 64);
    EXPECT_EQ(parse(p, {"--threads", c.text}), c.error) << c.text;
    if (c.error.empty()) {
      EXPECT_EQ(threads, std::stoi(c.text));
    }
  }
  double rate = 0;
  Parser p("prog", "");
  p.option("--rate", rate, "R", "").max(0.5);
  EXPECT_EQ(parse(p, {"--rate", "0.75"}), "--rate: '0.75' is more than 0.5");
  EXPECT_EQ(parse(p, {"--rate", "0.25"}), "");
  EXPECT_EQ(rate, 0.25);
}

TEST(CliChoices, StringAndNumber) {
  std::string policy = "expert";
  int only = 0;
  Parser p("prog", "");
  p.option("--policy", policy, "NAME", "").one_of({"expert", "random"});
  p.option("--only", only, "N", "").one_of({"3", "6", "9"});
  EXPECT_EQ(parse(p, {"--policy", "random", "--only", "6"}), "");
  EXPECT_EQ(policy, "random");
  EXPECT_EQ(only, 6);
  EXPECT_EQ(parse(p, {"--policy", "greedy"}), "--policy: 'greedy' is not one of expert, random");
  EXPECT_EQ(parse(p, {"--only", "4"}), "--only: '4' is not one of 3, 6, 9");
}

TEST(CliFlags, RepeatedScalarKeepsTheLastAndCountsAsGiven) {
  int n = 1;
  std::string s;
  Parser p("prog", "");
  p.option("--n", n, "N", "");
  p.option("--s", s, "S", "");
  EXPECT_FALSE(p.given("--n"));
  EXPECT_EQ(parse(p, {"--n", "2", "--n=3", "--s", "a", "--s", "b"}), "");
  EXPECT_EQ(n, 3);
  EXPECT_EQ(s, "b");
  EXPECT_TRUE(p.given("--n"));
  EXPECT_FALSE(p.given("--nope"));
}

TEST(CliFlags, SwitchesSetTheirValue) {
  bool resume = false, robot = true;
  Parser p("prog", "");
  p.flag("--resume", resume, "");
  p.flag("--no-robot", robot, "", false);
  EXPECT_EQ(parse(p, {"--no-robot", "--resume"}), "");
  EXPECT_TRUE(resume);
  EXPECT_FALSE(robot);
}

TEST(CliFlags, ActionGetsTheValueAndItsErrorsNameTheFlag) {
  std::vector<std::string> seen;
  Parser p("prog", "");
  p.action("--path", "X0,Y0,X1,Y1", "", [&](const std::string& v) {
    if (parse_list<double>(v).size() != 4) throw UsageError("'" + v + "' is not four numbers");
    seen.push_back(v);
  });
  EXPECT_EQ(parse(p, {"--path", "0,0,1,1", "--path", "1,2,3,4"}), "");
  EXPECT_EQ(seen, (std::vector<std::string>{"0,0,1,1", "1,2,3,4"}));
  EXPECT_EQ(parse(p, {"--path", "1,2"}), "--path: '1,2' is not four numbers");
  EXPECT_EQ(parse(p, {"--path", "1,2,3,y"}), "--path: 'y' is not a number");
}

TEST(CliPositionals, InOrderRequiredAndChecked) {
  std::string mode, file;
  int n = 0;
  Parser p("prog", "");
  p.positional("MODE", mode, "").one_of({"publish", "read"}).required();
  p.positional("FILE", file, "");
  p.option("--n", n, "N", "");
  EXPECT_EQ(parse(p, {"read", "--n", "4", "f.txt"}), "");
  EXPECT_EQ(mode, "read");
  EXPECT_EQ(file, "f.txt");
  EXPECT_EQ(n, 4);
  EXPECT_EQ(parse(p, {"write"}), "MODE: 'write' is not one of publish, read");
  EXPECT_EQ(parse(p, {"read", "a", "b"}), "unexpected argument 'b'");
  Parser q("prog", "");
  q.positional("MODE", mode, "").required();
  EXPECT_EQ(parse(q, {}), "MODE is required");
}

TEST(CliRequired, MissingFlagIsAnErrorButHelpIsNot) {
  std::string checkpoint;
  Parser p("prog", "");
  p.option("--checkpoint", checkpoint, "DIR", "").required();
  EXPECT_EQ(parse(p, {}), "--checkpoint is required");
  std::vector<const char*> argv = {"prog", "--help", "--checkpoint"};
  EXPECT_EQ(p.parse(3, argv.data()), Parsed::kHelp);
  EXPECT_EQ(parse(p, {"--checkpoint", "c"}), "");
}

TEST(CliHelp, NamesEveryFlagWithItsPlaceholderAndDefault) {
  int episodes = 100;
  double scale = 1200, lr = 3e-4;
  bool layer_norm = true, resume = false;
  std::string suite = "r6", config, scene;
  std::vector<std::string> suites = {"r3", "c3"};
  std::optional<int> guard;
  Parser p("prog", "Does things\nover two lines.");
  p.option("--episodes", episodes, "N", "episodes per suite").min(1);
  p.option("--scale", scale, "S", "pixels per metre");
  p.option("--lr", lr, "LR", "learning rate");
  p.option("--layer-norm", layer_norm, "0|1", "layer norm");
  p.option("--suite", suite, "NAME", "the suite").one_of({"r6", "c6"});
  p.option("--config", config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--suites", suites, "LIST", "suite names");
  p.option("--a-very-long-flag-name", guard, "0|1", "the guard\nas configured");
  p.flag("--resume", resume, "continue");
  p.positional("SCENE.yaml", scene, "a scene file");
  const std::string help = p.usage();
  const std::vector<std::string> expected = {
      "usage: prog [options] [SCENE.yaml]\n\nDoes things\nover two lines.\n\n",
      "  SCENE.yaml              a scene file\n",
      "  --episodes N            episodes per suite (default 100)\n",
      "  --scale S               pixels per metre (default 1200)\n",
      "  --lr LR                 learning rate (default 0.0003)\n",
      "  --layer-norm 0|1        layer norm (default 1)\n",
      "  --suite NAME            the suite (one of r6, c6) (default r6)\n",
      "  --config FILE           the world (default deploy/config/default.yaml)\n",
      "  --suites LIST           suite names (default r3,c3)\n",
      "  --a-very-long-flag-name 0|1\n                          the guard\n"
      "                          as configured\n",
      "  --resume                continue\n",
      "  -h, --help              this text\n"};
  for (const std::string& line : expected) {
    EXPECT_NE(help.find(line), std::string::npos) << line << "\nnot in\n" << help;
  }
}

// run_main with `args`: its status, stdout and stderr.
struct Ran {
  int status;
  std::string out, err;
};

Ran run(std::vector<std::string> args, const std::function<int()>& body) {
  int n = 5;
  Parser p("prog", "The description.");
  p.option("--n", n, "N", "a count").min(1);
  std::vector<const char*> argv = {"prog"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int status = run_main(p, static_cast<int>(argv.size()), argv.data(), body);
  Ran r{status, testing::internal::GetCapturedStdout(), testing::internal::GetCapturedStderr()};
  return r;
}

TEST(CliRunMain, Statuses) {
  const auto ok = [] { return 0; };
  Ran r = run({"--help"}, [] { return 9; });
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: prog [options]\n\nThe description.\n"), std::string::npos);
  EXPECT_NE(r.out.find("--n N"), std::string::npos);
  r = run({"-h"}, ok);
  EXPECT_EQ(r.status, 0);
  r = run({"--n", "abc"}, ok);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "prog: --n: 'abc' is not an integer (see --help)\n");
  EXPECT_EQ(r.out, "");
  r = run({"--n", "0"}, ok);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "prog: --n: '0' is less than 1 (see --help)\n");
  r = run({"--m"}, ok);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "prog: unknown option '--m' (see --help)\n");
  r = run({}, [] { return 3; });
  EXPECT_EQ(r.status, 3);
  r = run({}, []() -> int { throw std::runtime_error("no such file"); });
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "prog: no such file\n");
  r = run({}, []() -> int { throw UsageError("give exactly one of A or B"); });
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "prog: give exactly one of A or B (see --help)\n");
}

}  // namespace
}  // namespace flatslide::cli
