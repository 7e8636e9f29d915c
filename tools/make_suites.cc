// make_suites: generates the evaluation suites (the paper's r3/r6/r9 random
// and c3/c6/c9 challenging scenes, section 5.2, plus n9 with novel shapes)
// and writes them as suite files <out-dir>/<name>.yaml, version 1.
//
// Scene i of a suite is drawn with seed derive_seed(suite seed, i), so every
// scene can be regenerated on its own. After writing, each file is read back
// and checked: identical scenes, valid layouts, challenging where claimed.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "flatslide/scene_file.h"
#include "flatslide/scenegen.h"

#include "flatslide/cli.h"

namespace flatslide {
namespace {

constexpr int kSuiteVersion = 1;

struct SuiteRecipe {
  const char* name;
  bool challenging;
  int n_objects;
  int n_targets;
  bool novel_shapes;  // draw hexagons and trapezoids too (weighted double)
  uint64_t seed;
};

// Fixed seeds: changing one changes the suite; bump kSuiteVersion then.
constexpr SuiteRecipe kRecipes[] = {
    {"r3", false, 3, 1, false, 1003}, {"r6", false, 6, 2, false, 1006},
    {"r9", false, 9, 3, false, 1009}, {"c3", true, 3, 1, false, 2003},
    {"c6", true, 6, 2, false, 2006},  {"c9", true, 9, 3, false, 2009},
    {"n9", false, 9, 3, true, 3009},
};

struct Options {
  std::string out_dir = "deploy/suites";
  int count = 100;
  std::string only;  // one suite name, or "" for all
};

constexpr const char* kDescription =
    "Generates the evaluation suites as suite files DIR/<name>.yaml (version 1):\n"
    "  r3 r6 r9  random scenes, 3/6/9 objects, 1/2/3 targets\n"
    "  c3 c6 c9  challenging scenes (every target's straight slide toward each\n"
    "            graspable edge starts blocked by a non-target), same counts\n"
    "  n9        random scenes, 9 objects, 3 targets, novel shapes (hexagon,\n"
    "            trapezoid) mixed with the training shapes\n"
    "Default table, workspace and generator config; fixed seeds; scene i uses\n"
    "derive_seed(suite seed, i). Each file is read back and checked.";

void declare(cli::Parser& p, Options& o) {
  std::vector<std::string> names;
  for (const SuiteRecipe& r : kRecipes) names.push_back(r.name);
  p.option("--out-dir", o.out_dir, "DIR", "output folder, created if missing");
  p.option("--count", o.count, "N", "scenes per suite").min(1);
  p.option("--only", o.only, "NAME", "generate only this suite").one_of(names);
}

SceneGenConfig config_for(const SuiteRecipe& r) {
  SceneGenConfig c;
  if (r.novel_shapes) {
    c.shapes = {ShapeKind::kHexagon, ShapeKind::kHexagon, ShapeKind::kTrapezoid,
                ShapeKind::kTrapezoid};
    for (ShapeKind k : SceneGenConfig{}.shapes) c.shapes.push_back(k);
  }
  return c;
}

std::string generator_text(const SuiteRecipe& r) {
  std::string s = "make_suites v1: ";
  s += r.challenging ? "challenging_scene" : "random_scene";
  s += "(n_objects=" + std::to_string(r.n_objects) + ", n_targets=" + std::to_string(r.n_targets);
  s += r.novel_shapes ? ", shapes=novel+default" : ", shapes=default";
  s += "), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)";
  return s;
}

Suite generate(const SuiteRecipe& r, int count) {
  Suite suite{r.name, kSuiteVersion, r.seed, generator_text(r), {}};
  const SceneGenConfig config = config_for(r);
  for (int i = 0; i < count; ++i) {
    const uint64_t seed = derive_seed(r.seed, static_cast<uint64_t>(i));
    suite.scenes.push_back(
        r.challenging
            ? challenging_scene(TableSpec{}, WorkspaceConfig{}, config, r.n_objects, r.n_targets, seed)
            : random_scene(TableSpec{}, WorkspaceConfig{}, config, r.n_objects, r.n_targets, seed));
  }
  return suite;
}

bool same_scene(const Scene& a, const Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectSpec& p = a.objects[i];
    const ObjectSpec& q = b.objects[i];
    if (p.shape.kind != q.shape.kind || p.target != q.target || p.density != q.density ||
        std::memcmp(&p.shape.size_a, &q.shape.size_a, sizeof(double)) != 0 ||
        std::memcmp(&p.shape.size_b, &q.shape.size_b, sizeof(double)) != 0 ||
        std::memcmp(&p.shape.thickness, &q.shape.thickness, sizeof(double)) != 0 ||
        std::memcmp(&p.pose, &q.pose, sizeof(Pose2)) != 0) {
      return false;
    }
  }
  return a.table.size_x == b.table.size_x && a.table.size_y == b.table.size_y &&
         a.table.graspable == b.table.graspable;
}

// "" when the file at `path` reads back as `written` and every scene is
// valid (and challenging for a challenging recipe); otherwise why not.
std::string verify(const std::string& path, const Suite& written, const SuiteRecipe& r) {
  const Suite back = load_suite_file(path);
  if (back.name != written.name || back.version != written.version || back.seed != written.seed ||
      back.scenes.size() != written.scenes.size()) {
    return "header or scene count differs after reading back";
  }
  for (size_t i = 0; i < back.scenes.size(); ++i) {
    const std::string at = "scene " + std::to_string(i) + ": ";
    if (!same_scene(back.scenes[i], written.scenes[i])) return at + "differs after reading back";
    const std::string bad = check_layout(back.scenes[i], WorkspaceConfig{}, config_for(r));
    if (!bad.empty()) return at + bad;
    if (r.challenging && !is_challenging(back.scenes[i])) return at + "not challenging";
  }
  return "";
}

int run(const Options& o) {
  std::filesystem::create_directories(o.out_dir);
  for (const SuiteRecipe& r : kRecipes) {
    if (!o.only.empty() && o.only != r.name) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const Suite suite = generate(r, o.count);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::string path = o.out_dir + "/" + r.name + ".yaml";
    save_suite_file(path, suite);
    const std::string bad = verify(path, suite, r);
    if (!bad.empty()) {
      std::fprintf(stderr, "make_suites: %s: %s\n", path.c_str(), bad.c_str());
      return 1;
    }
    std::printf("%s: %zu scenes, generated in %.1f ms, written and verified\n", path.c_str(),
                suite.scenes.size(), ms);
  }
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("make_suites", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
