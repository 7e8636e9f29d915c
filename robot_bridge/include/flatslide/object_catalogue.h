// The lab's objects and the AprilTag on each one's top
// (deploy/config/objects.yaml), and the scene perception assembles from the
// tags it sees: the same Scene and ObjectState types the simulator uses, so
// the policy's observation is built by the same code as in training.
// Missing, duplicate or unknown tags and objects off the table are
// reported, never guessed.
#pragma once

#include <string>
#include <vector>

#include "flatslide/geometry.h"
#include "flatslide/scene.h"
#include "flatslide/task.h"

namespace flatslide {

struct CatalogueObject {
  int tag = 0;              // tag36h11 id on its top
  std::string name;         // for the operator: "red book"
  ShapeSpec shape;
  bool target = false;
  double density = 700;     // kg/m^3
  // The tag's centre and yaw in the object's body frame (m, m, rad): where
  // the tag sits relative to the centroid and the shape's x axis.
  Pose2 tag_in_body;
  double tag_size = 0.03;   // m, side of the tag's black square (printed with a one-cell white margin)
};

// A tag fixed on the table at a known point (its centre, table frame, m),
// printed square to the table's axes: its top edge toward +y, read left to
// right along +x.
struct TableTag {
  int id = 0;
  Vec2 at;
  double size = 0;  // m, side of its black square; 0 = unknown (its centre alone is fitted)
};

struct ObjectCatalogue {
  std::vector<CatalogueObject> objects;
  std::vector<TableTag> table_tags;  // at least 4: the homography's points
};

// Throws ConfigError ("file:line: key: what"): unknown keys, bad shapes,
// a tag id used twice.
ObjectCatalogue load_catalogue(const std::string& path);
ObjectCatalogue parse_catalogue(const std::string& text, const std::string& name_for_errors);

// One tag seen on the table plane: centre (m) and yaw (rad), table frame.
struct TagSighting {
  int id = 0;
  Pose2 pose;
};

struct PerceivedScene {
  Scene scene;                      // the objects seen, catalogue order
  std::vector<ObjectState> states;  // one per scene object, at rest on the table
  std::vector<int> tags;            // each scene object's tag
  std::vector<std::string> problems;  // empty: the scene may be acted on
  bool ok() const { return problems.empty(); }
};

// `table`: the table the policy was trained on.
PerceivedScene assemble_scene(const std::vector<TagSighting>& seen,
                              const ObjectCatalogue& catalogue, const TableSpec& table);

}  // namespace flatslide
