// Egocentric windows: the polygons re-rasterized in each window's frame.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flatslide/masks.h"
#include "raster.h"

namespace flatslide {

void MaskRenderer::draw_in_window(int j, Vec2 offset, float* plane) const {
  const int r = config_.ego_size;
  const double half = config_.ego_window / 2;   // m
  const double scale = r / config_.ego_window;  // px per m
  const int v0 = first_vertex_[j];
  const int n = first_vertex_[j + 1] - v0;
  raster::PixelPoint px[raster::kMaxVertices];
  for (int v = 0; v < n; ++v) {
    const Vec2 p = turned_[v0 + v] + offset;  // m, from the window centre
    px[v] = {(p.x + half) * scale, (half - p.y) * scale};
  }
  if (config_.ego_coverage) {
    raster::cover_polygon(px, n, plane, r, r, cover_rows_);
  } else {
    raster::fill_polygon(px, n, 1.0f, plane, r, r);
  }
}

void MaskRenderer::render_egocentric(const Scene& scene, const std::vector<ObjectState>& states,
                                     int k, float* out) {
  if (k < 0 || k >= static_cast<int>(states.size())) {
    throw std::invalid_argument("MaskRenderer: object " + std::to_string(k) + " out of range");
  }
  prepare(scene, states);
  render_window(scene, states, k, out);
}

void MaskRenderer::render_window(const Scene& scene, const std::vector<ObjectState>& states, int k,
                                 float* out) {
  const int r = config_.ego_size;
  const size_t plane = static_cast<size_t>(r) * r;
  std::fill(out, out + kEgoChannels * plane, 0.0f);
  auto channel = [&](EgoChannel c) { return out + static_cast<int>(c) * plane; };
  const double half = config_.ego_window / 2;  // m
  const Vec2 centre{states[k].pose.x, states[k].pose.y};
  for (size_t j = 0; j < states.size(); ++j) {
    if (states[j].fell) continue;
    const Vec2 offset = Vec2{states[j].pose.x, states[j].pose.y} - centre;
    const double reach = half + circumradius_[j];
    if (std::abs(offset.x) > reach || std::abs(offset.y) > reach) continue;
    const int ji = static_cast<int>(j);
    draw_in_window(ji, offset, channel(ji == k ? EgoChannel::kSelf : EgoChannel::kOthers));
    if (scene.objects[j].target) draw_in_window(ji, offset, channel(EgoChannel::kTargets));
  }
  // The table rectangle in window pixels.
  const Rect t = scene.table.rect();
  const double scale = r / config_.ego_window;  // px per m
  auto map = [&](double x, double y) {
    return raster::PixelPoint{(x - centre.x + half) * scale, (half - (y - centre.y)) * scale};
  };
  const raster::PixelPoint corners[4] = {map(t.x_min, t.y_min), map(t.x_max, t.y_min),
                                         map(t.x_max, t.y_max), map(t.x_min, t.y_max)};
  float* table = channel(EgoChannel::kTable);
  float* self = channel(EgoChannel::kSelf);
  float* others = channel(EgoChannel::kOthers);
  float* outside = channel(EgoChannel::kOutside);
  if (config_.ego_coverage) {
    raster::cover_polygon(corners, 4, table, r, r, cover_rows_);
    // Objects do not overlap, but rounding may sum a shared pixel above 1.
    for (EgoChannel c : {EgoChannel::kOthers, EgoChannel::kTargets}) {
      float* p = channel(c);
      for (size_t i = 0; i < plane; ++i) p[i] = std::min(p[i], 1.0f);
    }
    for (size_t i = 0; i < plane; ++i) {
      outside[i] = std::max(0.0f, std::min(1.0f, self[i] + others[i]) - table[i]);
    }
    return;
  }
  raster::fill_polygon(corners, 4, 1.0f, table, r, r);
  for (size_t i = 0; i < plane; ++i) {
    outside[i] = (self[i] != 0 || others[i] != 0) && table[i] == 0 ? 1.0f : 0.0f;
  }
}

void MaskRenderer::render_egocentric_all(const Scene& scene, const std::vector<ObjectState>& states,
                                         float* out) {
  prepare(scene, states);
  const size_t per = static_cast<size_t>(ego_floats_per_object());
  for (size_t k = 0; k < states.size(); ++k) {
    render_window(scene, states, static_cast<int>(k), out + k * per);
  }
}

}  // namespace flatslide
