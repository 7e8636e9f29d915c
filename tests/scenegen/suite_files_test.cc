#include <gtest/gtest.h>

#include <string>

#include "flatslide/scene_file.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

struct Expected {
  const char* name;
  int n_objects;
  bool challenging;
  bool novel;
};

class CheckedInSuite : public ::testing::TestWithParam<Expected> {};

TEST_P(CheckedInSuite, LoadsAsVersionOneWithValidScenesOfItsKind) {
  const Expected e = GetParam();
  const Suite suite =
      load_suite_file(std::string(FLATSLIDE_SOURCE_DIR) + "/deploy/suites/" + e.name + ".yaml");
  EXPECT_EQ(suite.name, e.name);
  EXPECT_EQ(suite.version, 1);
  ASSERT_EQ(suite.scenes.size(), 100u);
  SceneGenConfig config;
  if (e.novel) config.shapes.assign(kAllShapeKinds.begin(), kAllShapeKinds.end());
  bool any_novel = false;
  for (size_t i = 0; i < suite.scenes.size(); ++i) {
    const Scene& s = suite.scenes[i];
    ASSERT_EQ(static_cast<int>(s.objects.size()), e.n_objects) << "scene " << i;
    ASSERT_EQ(s.target_count(), e.n_objects / 3) << "scene " << i;
    ASSERT_EQ(check_layout(s, WorkspaceConfig{}, config), "") << "scene " << i;
    if (e.challenging) {
      ASSERT_TRUE(is_challenging(s)) << "scene " << i;
    }
    for (const ObjectSpec& o : s.objects) any_novel |= is_novel(o.shape.kind);
  }
  EXPECT_EQ(any_novel, e.novel);
}

INSTANTIATE_TEST_SUITE_P(
    AllSuites, CheckedInSuite,
    ::testing::Values(Expected{"r3", 3, false, false}, Expected{"r6", 6, false, false},
                      Expected{"r9", 9, false, false}, Expected{"c3", 3, true, false},
                      Expected{"c6", 6, true, false}, Expected{"c9", 9, true, false},
                      Expected{"n9", 9, false, true}),
    [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace flatslide
