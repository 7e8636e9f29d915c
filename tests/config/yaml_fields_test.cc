// The generic YAML reading layer, on a toy config section.
#include "flatslide/yaml_fields.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

#include "config_error_matcher.h"

namespace flatslide {
namespace {

enum class Colour { kRed, kGreen, kBlue };
constexpr std::array<Colour, 3> kColours = {Colour::kRed, Colour::kGreen, Colour::kBlue};
std::string_view colour_name(Colour c) {
  constexpr std::string_view names[] = {"red", "green", "blue"};
  return names[static_cast<int>(c)];
}

struct Toy {
  double speed = 1.0;  // m/s
  int count = 3;
  bool on = false;
  std::string name = "a";
  Colour colour = Colour::kRed;
  std::vector<double> weights;
};

Toy read_toy(const std::string& text) {
  Toy toy;
  MapReader root(parse_yaml(text, "toy.yaml"));
  if (auto section = root.get("section")) {
    MapReader r(*section);
    r.read("speed", toy.speed, closed(0, 5));
    r.read("count", toy.count, /*lo=*/1, /*hi=*/10);
    r.read("on", toy.on);
    r.read("name", toy.name);
    if (auto n = r.get("colour")) toy.colour = read_enum(*n, kColours, colour_name);
    if (auto n = r.get("weights")) {
      for_each_element(*n, [&](const YamlNode& e) { toy.weights.push_back(read_double(e, closed(0, 1))); });
    }
    r.finish();
  }
  root.finish();
  return toy;
}

std::string toy_error(const std::string& text) {
  return config_error_of([&] { read_toy(text); });
}

TEST(YamlFields, AbsentKeysKeepTheirDefaults) {
  const Toy toy = read_toy("section:\n  count: 7\n");
  EXPECT_EQ(toy.count, 7);
  EXPECT_EQ(toy.speed, 1.0);
  EXPECT_EQ(toy.name, "a");
}

TEST(YamlFields, EmptySectionReadsAsAllDefaults) {
  EXPECT_EQ(read_toy("section:\n").count, 3);
  EXPECT_EQ(read_toy("").count, 3);
}

TEST(YamlFields, ReadsEveryScalarKind) {
  const Toy toy = read_toy(
      "section:\n  speed: 2.5\n  count: +4\n  on: yes\n  name: bob\n  colour: blue\n"
      "  weights: [0.25, 1]\n");
  EXPECT_EQ(toy.speed, 2.5);
  EXPECT_EQ(toy.count, 4);
  EXPECT_TRUE(toy.on);
  EXPECT_EQ(toy.name, "bob");
  EXPECT_EQ(toy.colour, Colour::kBlue);
  EXPECT_EQ(toy.weights, (std::vector<double>{0.25, 1.0}));
}

TEST(YamlFields, OutOfRangeNamesFileLineKeyAndRange) {
  EXPECT_EQ(toy_error("section:\n  name: x\n  speed: 9\n"),
            "toy.yaml:3: section.speed: 9 is out of range [0.0, 5.0]");
  EXPECT_EQ(toy_error("section:\n  count: 11\n"),
            "toy.yaml:2: section.count: 11 is out of range [1, 10]");
}

TEST(YamlFields, NanIsOutOfEveryRange) {
  EXPECT_NE(toy_error("section:\n  speed: nan\n").find("out of range"), std::string::npos);
}

TEST(YamlFields, OpenRangeEndsAreWrittenWithParentheses) {
  EXPECT_EQ(open_closed(0, 0.3).str(), "(0.0, 0.3]");
  EXPECT_FALSE(open_closed(0, 0.3).contains(0));
  EXPECT_TRUE(open_closed(0, 0.3).contains(0.3));
}

TEST(YamlFields, StringWhereANumberIsExpectedIsATypeError) {
  EXPECT_EQ(toy_error("section:\n  speed: fast\n"),
            "toy.yaml:2: section.speed: expected a number, got 'fast'");
  EXPECT_EQ(toy_error("section:\n  count: 2.5\n"),
            "toy.yaml:2: section.count: expected an integer, got '2.5'");
  EXPECT_EQ(toy_error("section:\n  on: maybe\n"),
            "toy.yaml:2: section.on: expected true or false, got 'maybe'");
}

TEST(YamlFields, MapWhereAListIsExpectedIsATypeError) {
  EXPECT_EQ(toy_error("section:\n  weights: {a: 1}\n"),
            "toy.yaml:2: section.weights: expected a list, got a mapping");
  EXPECT_EQ(toy_error("section: [1, 2]\n"),
            "toy.yaml:1: section: expected a mapping, got a list");
}

TEST(YamlFields, ListElementErrorsNameTheIndex) {
  EXPECT_EQ(toy_error("section:\n  weights:\n    - 0.5\n    - 2\n"),
            "toy.yaml:4: section.weights[1]: 2 is out of range [0.0, 1.0]");
}

TEST(YamlFields, UnknownKeyListsAllowedKeysAndSuggestsTheNearest) {
  EXPECT_EQ(toy_error("section:\n  count: 2\n  sped: 2\n"),
            "toy.yaml:3: section.sped: unknown key 'sped'; allowed keys: speed, count, on, "
            "name, colour, weights; did you mean 'speed'?");
}

TEST(YamlFields, UnknownKeyFarFromAnyAllowedGetsNoSuggestion) {
  const std::string message = toy_error("section:\n  velocity: 2\n");
  EXPECT_NE(message.find("toy.yaml:2: section.velocity: unknown key"), std::string::npos);
  EXPECT_EQ(message.find("did you mean"), std::string::npos);
}

TEST(YamlFields, UnknownTopLevelKeyIsRejected) {
  EXPECT_EQ(toy_error("sectoin:\n  speed: 2\n"),
            "toy.yaml:1: sectoin: unknown key 'sectoin'; allowed keys: section; did you mean "
            "'section'?");
}

TEST(YamlFields, DuplicateKeyIsRejected) {
  EXPECT_EQ(toy_error("section:\n  speed: 1\n  speed: 2\n"),
            "toy.yaml:3: section.speed: duplicate key");
}

TEST(YamlFields, BadEnumNameListsTheAllowedNames) {
  EXPECT_EQ(toy_error("section:\n  colour: gren\n"),
            "toy.yaml:2: section.colour: unknown name 'gren'; allowed: red, green, blue; did "
            "you mean 'green'?");
}

TEST(YamlFields, SyntaxErrorNamesFileAndLine) {
  const std::string message = toy_error("section:\n  speed: 1\n  weights: [1, 2\n");
  EXPECT_EQ(message.rfind("toy.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
  const std::string tab = toy_error("section:\n\tspeed: 1\n");
  EXPECT_EQ(tab.rfind("toy.yaml:2: YAML syntax error", 0), 0u) << tab;
}

TEST(YamlFields, MissingFileNamesThePath) {
  const std::string message = config_error_of([] { read_text_file("/nonexistent/x.yaml"); });
  EXPECT_EQ(message.rfind("/nonexistent/x.yaml: cannot open file", 0), 0u) << message;
}

TEST(YamlFields, RequiredKeyThatIsAbsentIsNamed) {
  const std::string message = config_error_of([] {
    MapReader r(parse_yaml("a: 1\nb:\n  c: 2\n", "req.yaml"));
    r.get("a");
    MapReader b(r.require("b"));
    b.require("d");
  });
  EXPECT_EQ(message, "req.yaml:2: b.d: missing (this key is required)");
}

TEST(YamlFields, FindPathLocatesNestedKeysOrTheirDeepestAncestor) {
  const YamlNode root = parse_yaml("a:\n  b:\n    c: 1\n", "p.yaml");
  EXPECT_EQ(find_path(root, "a.b.c").line, 3);
  EXPECT_EQ(find_path(root, "a.b").line, 2);
  EXPECT_EQ(find_path(root, "a.x").line, 1);  // the line of key a
  EXPECT_EQ(find_path(root, "a.x").key, "a.x");
  EXPECT_EQ(root.node["a"]["b"]["c"].Scalar(), "1");  // the tree is unchanged
}

TEST(YamlFields, NearestNameNeedsACloseMatch) {
  EXPECT_EQ(nearest_name("timestpe", {"timestep", "njmax"}), "timestep");
  EXPECT_EQ(nearest_name("zz", {"timestep", "njmax"}), "");
}

TEST(YamlFields, FormatDoubleWritesFloatsReadersRecognise) {
  EXPECT_EQ(format_double(5), "5.0");
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.24), "-0.24");
  EXPECT_EQ(format_double(1e-6), "1.0e-06");
  EXPECT_EQ(format_double(1.5e-7), "1.5e-07");
}

TEST(YamlFields, FormatDoubleRoundTripsBitExactly) {
  std::mt19937_64 rng(/*seed=*/7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    double v = i % 2 ? uniform(rng) : std::bit_cast<double>(rng());
    if (!std::isfinite(v) || std::fabs(v) > 1e308) continue;
    const YamlNode n(YAML::Node(format_double(v)), "f", "v", 1);
    const double back = read_double(n, closed(-1e308, 1e308));
    ASSERT_EQ(std::bit_cast<uint64_t>(back), std::bit_cast<uint64_t>(v)) << format_double(v);
  }
}

}  // namespace
}  // namespace flatslide
