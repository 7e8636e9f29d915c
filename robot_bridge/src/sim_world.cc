#include "flatslide/sim_world.h"

#include <stdexcept>
#include <string>

namespace flatslide {

ObjectCatalogue catalogue_for_scene(const Scene& scene, const std::vector<TableTag>& table_tags) {
  ObjectCatalogue c;
  c.table_tags = table_tags;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& o = scene.objects[i];
    CatalogueObject entry;
    entry.tag = kFirstSceneTag + static_cast<int>(i);
    entry.name = "object " + std::to_string(i);
    entry.shape = o.shape;
    entry.target = o.target;
    entry.density = o.density;
    entry.tag_size = fitting_tag_size(o.shape, kMaxObjectTag, kTagClearance);
    if (entry.tag_size <= 0) {
      throw std::invalid_argument("no tag fits on object " + std::to_string(i) + " (" +
                                  std::string(shape_name(o.shape.kind)) + ")");
    }
    c.objects.push_back(entry);
  }
  return c;
}

SimCameraSetup camera_setup(const ObjectCatalogue& catalogue, const TableSpec& table) {
  SimCameraSetup s;
  s.scene.table = table;
  for (const CatalogueObject& o : catalogue.objects) {
    ObjectSpec spec;
    spec.shape = o.shape;
    spec.target = o.target;
    s.scene.objects.push_back(spec);
    s.object_tags.push_back({o.tag, o.tag_size, o.tag_in_body});
  }
  for (const TableTag& t : catalogue.table_tags) {
    s.table_tags.push_back({t.id, t.size > 0 ? t.size : 0.05, t.at});
  }
  return s;
}

}  // namespace flatslide
