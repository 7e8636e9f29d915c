// The object catalogue (object_catalogue.h): the shipped example, its
// errors, and the scene assembled from the tags seen.
#include "flatslide/object_catalogue.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flatslide/app_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

const char* kTwo = R"(table_tags: [{id: 0, x: -0.23, y: -0.19}, {id: 1, x: 0.23, y: -0.19}, {id: 2, x: 0.23, y: 0.19}, {id: 3, x: -0.23, y: 0.19}]
objects:
  - {tag: 10, name: book, shape: rectangle, size_a: 0.08, size_b: 0.06, thickness: 0.015, target: true}
  - {tag: 11, name: board, shape: rectangle, size_a: 0.07, size_b: 0.05, thickness: 0.012,
     tag_in_body: {x: 0.01, y: 0.0, yaw: 0.5}}
)";

std::string error_of(const std::string& text) {
  try {
    parse_catalogue(text, "o.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ObjectCatalogueTest, TheShippedExampleLoads) {
  const ObjectCatalogue c = load_catalogue(repository_root() + "/deploy/config/objects.yaml");
  EXPECT_EQ(c.table_tags.size(), 6u);
  EXPECT_EQ(c.table_tags[0].size, 0.05);
  EXPECT_EQ(c.objects[3].tag_size, 0.02);
  EXPECT_EQ(c.objects.size(), 5u);
  EXPECT_EQ(c.objects[2].shape.kind, ShapeKind::kDisc);
}

TEST(ObjectCatalogueTest, BadEntriesNameFileLineAndWhat) {
  EXPECT_NE(error_of("table_tags: [{id: 0, x: 0, y: 0}, {id: 1, x: 0, y: 0}, {id: 2, x: 0, y: 0}, {id: 10, x: 0, y: 0}]\nobjects:\n  - {tag: 10, shape: disc, size_a: 0.05, "
                     "size_b: 0.05, thickness: 0.01}\n").find("tag 10 is used twice"),
            std::string::npos);
  const std::string e = error_of("objects:\n  - {tag: 10, shape: squre, "
                                 "size_a: 0.05, size_b: 0.05, thickness: 0.01}\n");
  EXPECT_NE(e.find("o.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("squre"), std::string::npos) << e;
  EXPECT_NE(error_of("table_tags: [{id: 0, x: 0, y: 0}]\nobjects: []\n").find("at least 4"), std::string::npos);
  EXPECT_NE(error_of("objects:\n  - {shape: disc, size_a: 0.05, "
                     "size_b: 0.05, thickness: 0.01}\n").find("tag"), std::string::npos);
}

TEST(ObjectCatalogueTest, TagsBecomeTheSimulatorsSceneWithTheTagOffsetUndone) {
  const ObjectCatalogue c = parse_catalogue(kTwo, "o.yaml");
  const TableSpec table;
  // The board's tag sits 1 cm along its body x, turned 0.5 rad.
  const double yaw = 0.3;
  const Pose2 tag_pose{0.05 + 0.01 * std::cos(yaw), -0.02 + 0.01 * std::sin(yaw), yaw + 0.5};
  const PerceivedScene p = assemble_scene({{10, {-0.1, 0.05, 1.0}}, {11, tag_pose}, {2, {}}}, c, table);
  ASSERT_TRUE(p.ok()) << p.problems[0];
  ASSERT_EQ(p.scene.objects.size(), 2u);
  EXPECT_TRUE(p.scene.objects[0].target);
  EXPECT_NEAR(p.scene.objects[1].pose.x, 0.05, 1e-12);
  EXPECT_NEAR(p.scene.objects[1].pose.y, -0.02, 1e-12);
  EXPECT_NEAR(p.scene.objects[1].pose.yaw, yaw, 1e-12);
  EXPECT_NEAR(p.states[1].z, 0.006, 1e-12);  // at rest: half its thickness
  EXPECT_EQ(p.tags, (std::vector<int>{10, 11}));
}

TEST(ObjectCatalogueTest, MissingDuplicateUnknownAndOffTableAreReported) {
  const ObjectCatalogue c = parse_catalogue(kTwo, "o.yaml");
  const TableSpec table;
  const PerceivedScene p =
      assemble_scene({{10, {0.3, 0.0, 0.0}}, {77, {}}, {77, {0.01, 0.0, 0.0}}}, c, table);
  EXPECT_FALSE(p.ok());
  const auto has = [&](const std::string& s) {
    for (const std::string& q : p.problems) {
      if (q.find(s) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("tag 77 is in no catalogue entry"));
  EXPECT_TRUE(has("tag 77 is seen 2 times"));
  EXPECT_TRUE(has("object 'board' (tag 11) is not seen"));
  EXPECT_TRUE(has("object 'book' (tag 10) has its centroid off the table"));
}

}  // namespace
}  // namespace flatslide
