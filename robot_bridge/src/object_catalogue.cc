#include "flatslide/object_catalogue.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "flatslide/yaml_fields.h"

namespace flatslide {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

Pose2 read_tag_pose(const YamlNode& node) {
  MapReader r(node);
  Pose2 p;
  r.read("x", p.x, closed(-0.5, 0.5));
  r.read("y", p.y, closed(-0.5, 0.5));
  r.read("yaw", p.yaw, closed(-kTwoPi, kTwoPi));
  r.finish();
  return p;
}

CatalogueObject read_object(const YamlNode& node) {
  MapReader r(node);
  CatalogueObject o;
  o.tag = static_cast<int>(read_int(r.require("tag"), 0, 586));  // tag36h11 has 587 codes
  r.read("name", o.name);
  o.shape.kind = read_enum(r.require("shape"), kAllShapeKinds, shape_name);
  o.shape.size_a = read_double(r.require("size_a"), closed(0, 1));        // m
  o.shape.size_b = read_double(r.require("size_b"), closed(0, 1));        // m
  o.shape.thickness = read_double(r.require("thickness"), closed(0, 1));  // m
  r.read("target", o.target);
  r.read("density", o.density, closed(50, 20000));
  if (auto n = r.get("tag_in_body")) o.tag_in_body = read_tag_pose(*n);
  r.read("tag_size", o.tag_size, closed(0.005, 0.2));  // m
  r.finish();
  if (const std::string bad = validate_shape(o.shape); !bad.empty()) node.fail("invalid shape: " + bad);
  return o;
}

}  // namespace

ObjectCatalogue parse_catalogue(const std::string& text, const std::string& name_for_errors) {
  const YamlNode root = parse_yaml(text, name_for_errors);
  MapReader r(root);
  ObjectCatalogue c;
  std::set<int> used;
  if (auto n = r.get("table_tags")) {
    for_each_element(*n, [&](const YamlNode& e) {
      MapReader t(e);
      TableTag tag;
      tag.id = static_cast<int>(read_int(t.require("id"), 0, 586));
      tag.at.x = read_double(t.require("x"), closed(-2, 2));  // m, table frame
      tag.at.y = read_double(t.require("y"), closed(-2, 2));
      t.read("size", tag.size, closed(0, 0.5));  // m
      t.finish();
      if (!used.insert(tag.id).second) e.fail("tag " + std::to_string(tag.id) + " is used twice");
      c.table_tags.push_back(tag);
    });
  }
  for_each_element(r.require("objects"), [&](const YamlNode& e) {
    CatalogueObject o = read_object(e);
    if (!used.insert(o.tag).second) e.fail("tag " + std::to_string(o.tag) + " is used twice");
    c.objects.push_back(std::move(o));
  });
  r.finish();
  if (c.table_tags.size() < 4) root.fail("table_tags: at least 4 table tags are needed");
  return c;
}

ObjectCatalogue load_catalogue(const std::string& path) {
  return parse_catalogue(read_text_file(path), path);
}

PerceivedScene assemble_scene(const std::vector<TagSighting>& seen,
                              const ObjectCatalogue& catalogue, const TableSpec& table) {
  PerceivedScene out;
  out.scene.table = table;
  std::map<int, int> count;
  for (const TagSighting& t : seen) ++count[t.id];
  std::set<int> table_tags;
  for (const TableTag& t : catalogue.table_tags) table_tags.insert(t.id);
  for (const auto& [id, n] : count) {
    const bool known = table_tags.count(id) > 0 ||
                       std::any_of(catalogue.objects.begin(), catalogue.objects.end(),
                                   [id = id](const CatalogueObject& o) { return o.tag == id; });
    if (!known) out.problems.push_back("tag " + std::to_string(id) + " is in no catalogue entry");
    if (n > 1) out.problems.push_back("tag " + std::to_string(id) + " is seen " + std::to_string(n) + " times");
  }
  for (const CatalogueObject& o : catalogue.objects) {
    const auto t = std::find_if(seen.begin(), seen.end(), [&](const TagSighting& s) { return s.id == o.tag; });
    if (t == seen.end()) {
      out.problems.push_back("object '" + o.name + "' (tag " + std::to_string(o.tag) + ") is not seen");
      continue;
    }
    ObjectSpec spec;
    spec.shape = o.shape;
    spec.target = o.target;
    spec.density = o.density;
    const double yaw = t->pose.yaw - o.tag_in_body.yaw;
    const double c = std::cos(yaw), s = std::sin(yaw);
    spec.pose = {t->pose.x - (c * o.tag_in_body.x - s * o.tag_in_body.y),
                 t->pose.y - (s * o.tag_in_body.x + c * o.tag_in_body.y), std::remainder(yaw, kTwoPi)};
    if (!table.rect().contains({spec.pose.x, spec.pose.y})) {
      out.problems.push_back("object '" + o.name + "' (tag " + std::to_string(o.tag) +
                             ") has its centroid off the table");
    }
    ObjectState state;
    state.pose = spec.pose;
    state.z = o.shape.thickness / 2;
    out.scene.objects.push_back(spec);
    out.states.push_back(state);
    out.tags.push_back(o.tag);
  }
  return out;
}

}  // namespace flatslide
