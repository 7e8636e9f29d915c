#include "placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace flatslide {

namespace {

bool inside_rect(const Polygon& poly, const Rect& rect) {
  return std::all_of(poly.begin(), poly.end(), [&](Vec2 p) { return rect.contains(p); });
}

Rect shrunk(const Rect& r, double by) {
  return {r.x_min + by, r.x_max - by, r.y_min + by, r.y_max - by};
}

bool in_reach(Vec2 p, const WorkspaceConfig& workspace) {
  return norm(p - workspace.robot_base) <= workspace.usable_reach();
}

// "" when the shape obeys validate_shape and the config's ranges.
std::string check_shape(const ShapeSpec& s, const SceneGenConfig& config) {
  const std::string bad = validate_shape(s);
  if (!bad.empty()) return bad;
  if (std::find(config.shapes.begin(), config.shapes.end(), s.kind) == config.shapes.end()) {
    return "shape kind " + std::string(shape_name(s.kind)) + " is not in config.shapes";
  }
  auto out = [](double v, double lo, double hi) { return v < lo || v > hi; };
  if (out(s.size_a, config.size_min, config.size_max) ||
      out(s.size_b, config.size_min, config.size_max)) {
    return "size outside [size_min, size_max]";
  }
  if (out(s.thickness, config.thickness_min, config.thickness_max)) {
    return "thickness outside [thickness_min, thickness_max]";
  }
  return "";
}

}  // namespace

bool too_close(const Polygon& a, const Polygon& b, double gap) {
  return rects_overlap(bounding_rect(a), bounding_rect(b), gap) && convex_overlap(a, b, gap);
}

std::string check_layout(const Scene& scene, const WorkspaceConfig& workspace,
                         const SceneGenConfig& config) {
  const Rect free = shrunk(scene.table.rect(), config.edge_clearance);
  std::vector<Polygon> fps;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& o = scene.objects[i];
    const std::string who = "object " + std::to_string(i) + ": ";
    const std::string bad = check_shape(o.shape, config);
    if (!bad.empty()) return who + bad;
    fps.push_back(world_footprint(o));
    if (!inside_rect(fps.back(), free)) return who + "footprint closer to the table edge than edge_clearance";
    if (!in_reach({o.pose.x, o.pose.y}, workspace)) return who + "centroid beyond the usable reach";
    for (size_t j = 0; j < i; ++j) {
      if (too_close(fps[i], fps[j], config.min_gap)) {
        return who + "closer than min_gap to object " + std::to_string(j);
      }
    }
  }
  return "";
}

namespace scenegen_detail {

void validate_request(const SceneGenConfig& c, int n_objects, int n_targets) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("scenegen: " + what); };
  if (n_objects < 0) fail("n_objects must be >= 0, got " + std::to_string(n_objects));
  if (n_targets < 0 || n_targets > n_objects) {
    fail("n_targets must be in [0, n_objects=" + std::to_string(n_objects) + "], got " +
         std::to_string(n_targets));
  }
  if (c.shapes.empty()) fail("config.shapes is empty");
  if (!(c.size_min > 0 && c.size_min <= c.size_max)) fail("config needs 0 < size_min <= size_max");
  if (!(c.thickness_min > 0 && c.thickness_min <= c.thickness_max)) {
    fail("config needs 0 < thickness_min <= thickness_max");
  }
  if (c.min_gap < 0 || c.edge_clearance < 0) fail("config min_gap and edge_clearance must be >= 0");
  if (c.max_attempts <= 0) fail("config.max_attempts must be > 0");
}

ShapeSpec sample_shape(const SceneGenConfig& c, SceneRng& rng) {
  for (int i = 0; i < 1000; ++i) {
    // Fixed draw order (kind, a, b, thickness) whatever the kind uses.
    ShapeSpec s;
    s.kind = c.shapes[rng.index(c.shapes.size())];
    s.size_a = rng.uniform(c.size_min, c.size_max);
    s.size_b = rng.uniform(c.size_min, c.size_max);
    s.thickness = rng.uniform(c.thickness_min, c.thickness_max);
    if (validate_shape(s).empty()) return s;
  }
  throw std::invalid_argument(
      "scenegen: 1000 shapes drawn from the config all failed validate_shape "
      "(sizes or thickness out of the valid ranges?)");
}

double sample_yaw(SceneRng& rng) { return rng.uniform(-std::numbers::pi, std::numbers::pi); }

Placer::Placer(const TableSpec& table, const WorkspaceConfig& workspace,
               const SceneGenConfig& config)
    : workspace_(workspace), config_(config) {
  scene_.table = table;
}

Rect Placer::free_rect() const { return shrunk(scene_.table.rect(), config_.edge_clearance); }

bool Placer::fits(const Polygon& fp, Vec2 centroid) const {
  if (!in_reach(centroid, workspace_) || !inside_rect(fp, free_rect())) return false;
  for (const Polygon& other : footprints_) {
    if (too_close(fp, other, config_.min_gap)) return false;
  }
  return true;
}

bool Placer::try_add(const ShapeSpec& shape, const Pose2& pose, bool target,
                     const std::function<bool(const Polygon&)>& accept) {
  ++attempts_;
  Polygon fp = world_footprint(shape, pose);
  if (accept && !accept(fp)) return false;
  if (!fits(fp, {pose.x, pose.y})) return false;
  ObjectSpec o;
  o.shape = shape;
  o.pose = pose;
  o.target = target;
  scene_.objects.push_back(o);
  footprints_.push_back(std::move(fp));
  return true;
}

bool Placer::add_anywhere(SceneRng& rng, bool target, int tries,
                          const std::function<bool(const Polygon&)>& accept) {
  const Rect r = free_rect();
  for (int i = 0; i < tries && !exhausted(); ++i) {
    const ShapeSpec shape = sample_shape(config_, rng);
    Pose2 pose;
    pose.x = rng.uniform(r.x_min, r.x_max);
    pose.y = rng.uniform(r.y_min, r.y_max);
    pose.yaw = sample_yaw(rng);
    if (try_add(shape, pose, target, accept)) return true;
  }
  return false;
}

void Placer::clear() {
  scene_.objects.clear();
  footprints_.clear();
}

void Placer::fail(std::string_view what, int n_objects) const {
  std::ostringstream msg;
  msg << "scenegen: could not place a " << what << " scene of " << n_objects
      << " objects on a " << scene_.table.size_x << " m x " << scene_.table.size_y
      << " m table within max_attempts=" << config_.max_attempts
      << " candidate poses; use fewer or smaller objects or raise max_attempts";
  throw std::runtime_error(msg.str());
}

Scene Placer::take_shuffled(SceneRng& rng) {
  // Fisher-Yates with SceneRng::index, so the order is portable too.
  std::vector<ObjectSpec>& objs = scene_.objects;
  for (size_t i = objs.size(); i > 1; --i) std::swap(objs[i - 1], objs[rng.index(i)]);
  footprints_.clear();
  return std::move(scene_);
}

}  // namespace scenegen_detail
}  // namespace flatslide
