// Cross-field checks of the app config, run after every key passed its range.
#include <algorithm>

#include "app_config_internal.h"

namespace flatslide {

namespace {

// Throws at `key` (dotted, located in the YAML tree) unless `ok`.
void expect(bool ok, const YamlNode& root, std::string_view key, const std::string& what) {
  if (!ok) find_path(root, key).fail(what);
}

// "[x_min, x_max] x [y_min, y_max] m". Built by appending: GCC 12 at -O3
// gives a false -Wrestrict on "literal" + std::string chains.
std::string rect_text(const Rect& r) {
  std::string out = "[";
  out.append(format_double(r.x_min)).append(", ").append(format_double(r.x_max));
  out.append("] x [").append(format_double(r.y_min)).append(", ");
  out.append(format_double(r.y_max)).append("] m");
  return out;
}

void check_sim(const SimConfig& sim, const YamlNode& root) {
  expect(sim.primitive.d_min <= sim.primitive.d_max, root, "primitive.d_min",
         format_double(sim.primitive.d_min) + " exceeds primitive.d_max " +
             format_double(sim.primitive.d_max));
  expect(sim.pusher.settle_hold <= sim.pusher.settle_cap, root, "pusher.settle_hold",
         format_double(sim.pusher.settle_hold) + " exceeds pusher.settle_cap " +
             format_double(sim.pusher.settle_cap));
  const WorkspaceConfig& w = sim.workspace;
  expect(w.reach_margin < w.reach_radius, root, "workspace.reach_margin",
         format_double(w.reach_margin) + " must be less than workspace.reach_radius " +
             format_double(w.reach_radius));
  const Rect& cam = w.camera_region;
  expect(cam.x_min < cam.x_max && cam.y_min < cam.y_max, root, "workspace.camera_region",
         "empty region " + rect_text(cam) + ": need x_min < x_max and y_min < y_max");
}

void check_table(const AppConfig& c, const YamlNode& root) {
  const Rect table = c.table.rect();
  const Rect& cam = c.sim.workspace.camera_region;
  // The camera may see only part of the table (the paper's Figure 1), but
  // must see some of it, or the table mask I_t is empty.
  const bool overlap = cam.x_min < table.x_max && table.x_min < cam.x_max &&
                       cam.y_min < table.y_max && table.y_min < cam.y_max;
  expect(overlap, root, "table",
         "the table " + rect_text(table) + " must overlap workspace.camera_region " +
             rect_text(cam));
  const bool any_edge = std::any_of(c.table.graspable.begin(), c.table.graspable.end(),
                                    [](bool g) { return g; });
  expect(any_edge, root, "table.graspable_edges", "at least one graspable edge is required");
}

void check_scenes(const AppConfig& c, const YamlNode& root) {
  const SceneGenConfig& s = c.scenes;
  expect(s.size_min <= s.size_max, root, "scenes.size_min",
         format_double(s.size_min) + " exceeds scenes.size_max " + format_double(s.size_max));
  expect(s.thickness_min <= s.thickness_max, root, "scenes.thickness_min",
         format_double(s.thickness_min) + " exceeds scenes.thickness_max " +
             format_double(s.thickness_max));
  const double room = std::min(c.table.size_x, c.table.size_y) - 2 * s.edge_clearance;
  expect(s.size_min <= room, root, "scenes.edge_clearance",
         "no object of scenes.size_min " + format_double(s.size_min) +
             " m fits on the table inside this clearance");
  expect(!s.shapes.empty(), root, "scenes.shapes", "at least one shape is required");
}

}  // namespace

void check_app_config(const AppConfig& config, const YamlNode& root) {
  check_sim(config.sim, root);
  check_table(config, root);
  check_scenes(config, root);
}

}  // namespace flatslide
