// Observation images of a scene: global masks over the camera region and
// egocentric masks around each object (the paper's section 4.1), rasterized
// from the footprint polygons on the CPU (no OpenGL, no image resampling).
//
// Pixel rule (all masks): a pixel is set when its centre lies inside the
// polygon (exact in double precision, even-odd; a centre exactly on a left
// edge is inside, on a right edge outside). A w x h cm rectangle on a 1 cm
// grid with its sides on pixel boundaries covers exactly w x h pixels.
// The fill is our own scanline (src/raster.cc), not cv::fillConvexPoly:
// OpenCV 4.6 sets columns round(x_left)..round(x_right) and the outline, so
// a polygon w px wide always covers w + 1 px (measured; at 16 px over 0.30 m
// a 6 cm square shows as 4-5 px instead of 3.2). Ours is also about twice as
// fast (masks_bench prints both).
//
// Image orientation (all masks): a top view with table x to the right and
// table y up. Row 0 is the window's y_max side, column 0 its x_min side;
// pixel (r, c) has its centre at
//   x = x_min + (c + 0.5) * pixel_width,  y = y_max - (r + 0.5) * pixel_height.
//
// Values: 0 or 1, as CV_8U in GlobalMasks and as float elsewhere; with
// MaskConfig::ego_coverage the egocentric windows hold instead the fraction
// of each pixel's area a channel covers (exact, 0 to 1), so an edge's
// position shows to a fraction of a pixel (8 px over 0.30 m are 3.75 cm
// each). Their kOutside plane is then max(0, self + others - table), the
// part of a pixel's objects that cannot lie on the table's part of it (a
// lower bound of the off-table area).
// Objects whose state says `fell` are drawn in no mask.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "flatslide/object_features.h"
#include "flatslide/scene.h"
#include "flatslide/sim_config.h"
#include "flatslide/task.h"

namespace flatslide {

struct MaskConfig {
  int global_width = 64;     // px, columns across camera_region's x extent
  int global_height = 64;    // px, rows across camera_region's y extent
  int ego_size = 24;         // px, R: egocentric masks are R x R
  double ego_window = 0.30;  // m, side of the square egocentric window
  bool ego_coverage = false; // egocentric pixels hold covered area fractions, not 0 / 1
};

// Empty when valid, else a sentence naming the bad field. Valid: sizes 1 to
// 4096 px, ego_window > 0.
std::string validate(const MaskConfig& config);

// Channels of the global masks (the float layout's plane order).
enum class GlobalChannel { kObjects = 0, kTable = 1, kOutside = 2, kTargets = 3 };
inline constexpr int kGlobalChannels = 4;

// Global masks over WorkspaceConfig::camera_region, each global_height rows
// x global_width columns, CV_8U, values 0/1.
struct GlobalMasks {
  cv::Mat objects;  // I_o: every object footprint
  cv::Mat table;    // I_t: the table rectangle (clipped to the region)
  cv::Mat outside;  // I_x = AND(XOR(I_o, I_t), I_o): object pixels off the table
  cv::Mat targets;  // I_g: target footprints
};

// Channels of an egocentric window (the float layout's plane order).
enum class EgoChannel {
  kSelf = 0,     // object k
  kOthers = 1,   // every object but k
  kTargets = 2,  // every target, k included when it is one
  kTable = 3,    // the table rectangle
  kOutside = 4,  // I_x in the window: object pixels (k's and others') off the table
};
inline constexpr int kEgoChannels = 5;

// Renders masks and per-object feature vectors. The egocentric window of
// object k is ego_window metres square, centred on k's centroid (pose x, y),
// its axes those of the TABLE frame (not turned with k's yaw), so an action
// angle theta in the table frame points the same way in every window.
//
// Owns scratch buffers and caches footprints while the scene's shapes stay
// the same: after the first call with a scene no call allocates. Not
// thread-safe: one renderer per thread. Every method throws
// std::invalid_argument when states.size() != scene.objects.size() (or k is
// out of range); the constructor when validate(config) fails or
// workspace.camera_region is empty.
class MaskRenderer {
 public:
  MaskRenderer(const MaskConfig& config, const WorkspaceConfig& workspace);

  const MaskConfig& config() const { return config_; }

  // I_o, I_t, I_x, I_g; reallocates `out`'s images only when their size or
  // type differs.
  void render_global(const Scene& scene, const std::vector<ObjectState>& states, GlobalMasks& out);
  // The same as floats: kGlobalChannels planes of global_height x
  // global_width, in GlobalChannel order.
  void render_global(const Scene& scene, const std::vector<ObjectState>& states, float* out);

  // Floats of one object's window: kEgoChannels planes of R x R.
  int ego_floats_per_object() const;
  // Object k's window into out[0 .. ego_floats_per_object()).
  void render_egocentric(const Scene& scene, const std::vector<ObjectState>& states, int k,
                         float* out);
  // Every object's window: n x kEgoChannels x R x R floats, object-major.
  void render_egocentric_all(const Scene& scene, const std::vector<ObjectState>& states,
                             float* out);

  // n x kObjectFeatureSize floats, layout in object_features.h. `status`
  // is evaluate_task's judgement of the same states.
  void write_features(const Scene& scene, const std::vector<ObjectState>& states,
                      const TaskStatus& status, float* out);

 private:
  void cache_shapes(const Scene& scene);
  void prepare(const Scene& scene, const std::vector<ObjectState>& states);
  template <class T>
  void global_planes(const Scene& scene, const std::vector<ObjectState>& states,
                     T* const (&planes)[kGlobalChannels]);
  // Object k's window; prepare() done.
  void render_window(const Scene& scene, const std::vector<ObjectState>& states, int k, float* out);
  // Fills object j's footprint, offset by `offset` (m, j's centroid minus
  // the window centre), into an R x R plane of object k's window.
  void draw_in_window(int j, Vec2 offset, float* plane) const;

  MaskConfig config_;
  WorkspaceConfig workspace_;
  std::vector<ShapeSpec> cached_shapes_;  // shapes the cache below is for
  std::vector<double> circumradius_;      // m, per object
  std::vector<double> area_;              // m^2, per object
  std::vector<int> first_vertex_;         // per object + 1, into body_/turned_
  std::vector<Vec2> body_;                // footprints, body frame
  std::vector<Vec2> turned_;              // footprints turned by yaw (table axes)
  mutable std::vector<double> cover_rows_;  // raster::cover_polygon's row sums
};

// Writes PNG pictures (0/255) of the global masks and of object k's
// egocentric masks into `dir` (created if missing): global_objects.png,
// global_table.png, global_outside.png, global_targets.png, global_all.png
// (the four side by side), ego_<k>.png (the five channels side by side,
// enlarged `ego_zoom` times). Throws std::runtime_error naming the file
// when one cannot be written.
void save_masks_png(const std::string& dir, const Scene& scene,
                    const std::vector<ObjectState>& states, const MaskConfig& config,
                    const WorkspaceConfig& workspace, int k, int ego_zoom = 8);

}  // namespace flatslide
