// docs/layers.md against the tree's includes, and the checker against small
// trees made here so that it is seen to catch each kind of crossing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "layer_check.h"

namespace flatslide::layers {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// common/low (owns low.h, plain.h), common/high (owns high.h), a process
// folder proc with a main, all allowed as the table says.
fs::path small_tree(const std::string& name) {
  const fs::path root = fs::path(::testing::TempDir()) / name;
  fs::remove_all(root);
  write(root / "common/low/include/flatslide/low.h", "#pragma once\n");
  write(root / "common/low/include/flatslide/plain.h", "#pragma once\n");
  write(root / "common/high/include/flatslide/high.h", "#include \"flatslide/low.h\"\n");
  write(root / "common/high/src/high.cc", "#include \"flatslide/high.h\"\n");
  write(root / "proc/CMakeLists.txt", "");
  write(root / "proc/include/flatslide/proc.h", "#include \"flatslide/high.h\"\n");
  write(root / "proc/src/main.cc", "#include \"flatslide/proc.h\"\n#include \"flatslide/low.h\"\n");
  return root;
}

const char* kSmallTable =
    "| folder | may include |\n"
    "|---|---|\n"
    "| common/low | |\n"
    "| common/high | common/low |\n"
    "| proc | common/high |\n"
    "| proc main | common/high, common/low (low.h) |\n";

TEST(Layers, TheTreeKeepsToDocsLayersMd) {
  const fs::path root = FLATSLIDE_SOURCE_DIR;
  const LayerTable table = parse_layer_table(read(root / "docs/layers.md"));
  const auto violations = check_layers(root, table);
  EXPECT_TRUE(violations.empty()) << joined(violations);
}

TEST(Layers, ASmallTreeThatKeepsItsTableHasNoViolation) {
  const fs::path root = small_tree("layers_clean");
  const auto v = check_layers(root, parse_layer_table(kSmallTable));
  EXPECT_TRUE(v.empty()) << joined(v);
}

TEST(Layers, AnIncludeUpwardsIsReportedWithFileLineAndHeader) {
  const fs::path root = small_tree("layers_upward");
  write(root / "common/low/src/low.cc", "// low\n#include \"flatslide/proc.h\"\n");
  const auto v = check_layers(root, parse_layer_table(kSmallTable));
  ASSERT_EQ(v.size(), 1u) << joined(v);
  EXPECT_NE(v[0].find("common/low/src/low.cc:2: flatslide/proc.h"), std::string::npos) << v[0];
  EXPECT_NE(v[0].find("common/low may not include proc"), std::string::npos) << v[0];
}

TEST(Layers, AHeaderListAllowsOnlyTheHeadersItNames) {
  const fs::path root = small_tree("layers_headers");
  write(root / "proc/src/main.cc", "#include \"flatslide/plain.h\"\n");
  const auto v = check_layers(root, parse_layer_table(kSmallTable));
  ASSERT_EQ(v.size(), 1u) << joined(v);
  EXPECT_NE(v[0].find("proc main may not include common/low"), std::string::npos) << v[0];
}

TEST(Layers, TheMainRowAppliesOnlyToSrcMainCc) {
  const fs::path root = small_tree("layers_main_only");
  write(root / "proc/src/core.cc", "#include \"flatslide/low.h\"\n");  // proc's row lacks low
  const auto v = check_layers(root, parse_layer_table(kSmallTable));
  ASSERT_EQ(v.size(), 1u) << joined(v);
  EXPECT_NE(v[0].find("proc/src/core.cc:1"), std::string::npos) << v[0];
}

TEST(Layers, AFolderMissingFromTheTableAndAnUnownedHeaderAreReported) {
  const fs::path root = small_tree("layers_unlisted");
  write(root / "common/extra/src/x.cc", "#include \"flatslide/nowhere.h\"\n");
  const auto v = check_layers(root, parse_layer_table(kSmallTable));
  ASSERT_EQ(v.size(), 1u) << joined(v);  // an unlisted folder's files are not read further
  EXPECT_NE(v[0].find("common/extra: not in the layer table"), std::string::npos) << v[0];
  write(root / "common/low/src/y.cc", "#include \"flatslide/nowhere.h\"\n");
  const auto w = check_layers(root, parse_layer_table(kSmallTable));
  ASSERT_EQ(w.size(), 2u) << joined(w);
  EXPECT_NE(joined(w).find("y.cc:1: flatslide/nowhere.h: no folder's include/"), std::string::npos)
      << joined(w);
}

TEST(Layers, AMalformedEntryIsAnErrorNamingTheRow) {
  EXPECT_THROW(parse_layer_table("| a | b (c.h |\n"), std::invalid_argument);
  EXPECT_THROW(parse_layer_table("no table here\n"), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide::layers
