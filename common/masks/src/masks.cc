#include "flatslide/masks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "raster.h"

namespace flatslide {
namespace {

bool same_shape(const ShapeSpec& a, const ShapeSpec& b) {
  return a.kind == b.kind && a.size_a == b.size_a && a.size_b == b.size_b &&
         a.thickness == b.thickness;
}

// out = a AND NOT b (equal to AND(XOR(a, b), a) for 0/1 images).
template <class T>
void and_not(const T* a, const T* b, T* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = (a[i] != 0 && b[i] == 0) ? T(1) : T(0);
}

}  // namespace

std::string validate(const MaskConfig& c) {
  auto bad = [](int px) { return px < 1 || px > 4096; };
  if (bad(c.global_width)) return "global_width must be 1 to 4096 px";
  if (bad(c.global_height)) return "global_height must be 1 to 4096 px";
  if (bad(c.ego_size)) return "ego_size must be 1 to 4096 px";
  if (!(c.ego_window > 0)) return "ego_window must be > 0 m";
  return {};
}

MaskRenderer::MaskRenderer(const MaskConfig& config, const WorkspaceConfig& workspace)
    : config_(config), workspace_(workspace) {
  const std::string err = validate(config);
  if (!err.empty()) throw std::invalid_argument("MaskConfig: " + err);
  const Rect& r = workspace.camera_region;
  if (!(r.width() > 0 && r.height() > 0)) {
    throw std::invalid_argument("WorkspaceConfig: camera_region must have positive size");
  }
}

int MaskRenderer::ego_floats_per_object() const {
  return kEgoChannels * config_.ego_size * config_.ego_size;
}

// Recomputes the footprint cache unless it already holds the scene's shapes.
void MaskRenderer::cache_shapes(const Scene& scene) {
  const size_t n = scene.objects.size();
  bool same = cached_shapes_.size() == n;
  for (size_t i = 0; same && i < n; ++i) {
    same = same_shape(cached_shapes_[i], scene.objects[i].shape);
  }
  if (same) return;
  cached_shapes_.clear();
  circumradius_.clear();
  area_.clear();
  body_.clear();
  first_vertex_.assign(1, 0);
  for (const ObjectSpec& o : scene.objects) {
    const Polygon fp = footprint(o.shape);
    if (fp.size() < 3 || fp.size() > static_cast<size_t>(raster::kMaxVertices)) {
      cached_shapes_.clear();  // a partial cache must not match next time
      throw std::invalid_argument("MaskRenderer: footprint with " + std::to_string(fp.size()) +
                                  " vertices");
    }
    double r = 0;
    for (const Vec2& p : fp) r = std::max(r, norm(p));
    cached_shapes_.push_back(o.shape);
    circumradius_.push_back(r);
    area_.push_back(area(fp));
    body_.insert(body_.end(), fp.begin(), fp.end());
    first_vertex_.push_back(static_cast<int>(body_.size()));
  }
}

// Checks the sizes, refreshes the cache, turns every footprint by its yaw.
void MaskRenderer::prepare(const Scene& scene, const std::vector<ObjectState>& states) {
  const size_t n = scene.objects.size();
  if (states.size() != n) {
    throw std::invalid_argument("MaskRenderer: " + std::to_string(states.size()) + " states for " +
                                std::to_string(n) + " objects");
  }
  cache_shapes(scene);
  turned_.resize(body_.size());
  for (size_t i = 0; i < n; ++i) {
    const double c = std::cos(states[i].pose.yaw);
    const double s = std::sin(states[i].pose.yaw);
    for (int v = first_vertex_[i]; v < first_vertex_[i + 1]; ++v) {
      turned_[v] = {c * body_[v].x - s * body_[v].y, s * body_[v].x + c * body_[v].y};
    }
  }
}

template <class T>
void MaskRenderer::global_planes(const Scene& scene, const std::vector<ObjectState>& states,
                                 T* const (&planes)[kGlobalChannels]) {
  prepare(scene, states);
  const int w = config_.global_width;
  const int h = config_.global_height;
  const size_t plane = static_cast<size_t>(w) * h;
  for (T* p : planes) std::fill(p, p + plane, T(0));
  const Rect& region = workspace_.camera_region;
  const raster::PixelGrid grid{region.x_min, region.y_max, w / region.width(), h / region.height()};
  T* objects = planes[static_cast<int>(GlobalChannel::kObjects)];
  T* table = planes[static_cast<int>(GlobalChannel::kTable)];
  T* outside = planes[static_cast<int>(GlobalChannel::kOutside)];
  T* targets = planes[static_cast<int>(GlobalChannel::kTargets)];
  raster::PixelPoint px[raster::kMaxVertices];
  for (size_t j = 0; j < states.size(); ++j) {
    if (states[j].fell) continue;
    const int v0 = first_vertex_[j];
    const int n = first_vertex_[j + 1] - v0;
    for (int v = 0; v < n; ++v) {
      const Vec2 p = turned_[v0 + v];
      px[v] = grid.map(p.x + states[j].pose.x, p.y + states[j].pose.y);
    }
    raster::fill_polygon(px, n, T(1), objects, w, h);
    if (scene.objects[j].target) raster::fill_polygon(px, n, T(1), targets, w, h);
  }
  const Rect t = scene.table.rect();
  const raster::PixelPoint corners[4] = {grid.map(t.x_min, t.y_min), grid.map(t.x_max, t.y_min),
                                         grid.map(t.x_max, t.y_max), grid.map(t.x_min, t.y_max)};
  raster::fill_polygon(corners, 4, T(1), table, w, h);
  and_not(objects, table, outside, plane);
}

void MaskRenderer::render_global(const Scene& scene, const std::vector<ObjectState>& states,
                                 float* out) {
  const size_t plane = static_cast<size_t>(config_.global_width) * config_.global_height;
  float* const planes[kGlobalChannels] = {out, out + plane, out + 2 * plane, out + 3 * plane};
  global_planes(scene, states, planes);
}

void MaskRenderer::render_global(const Scene& scene, const std::vector<ObjectState>& states,
                                 GlobalMasks& out) {
  cv::Mat* mats[kGlobalChannels] = {&out.objects, &out.table, &out.outside, &out.targets};
  for (cv::Mat* m : mats) {
    if (!m->isContinuous()) m->release();  // a view into a larger image
    m->create(config_.global_height, config_.global_width, CV_8U);
  }
  unsigned char* const planes[kGlobalChannels] = {out.objects.data, out.table.data,
                                                  out.outside.data, out.targets.data};
  global_planes(scene, states, planes);
}

}  // namespace flatslide
