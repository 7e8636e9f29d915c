// Internal to flatslide_scenegen: rejection-sampling placement shared by the
// random and challenging generators. Table frame, metres, radians.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "flatslide/scenegen.h"

namespace flatslide::scenegen_detail {

// Throws std::invalid_argument naming the bad count or config field.
void validate_request(const SceneGenConfig& config, int n_objects, int n_targets);

// A shape drawn from config, resampled until validate_shape accepts it.
// Throws std::invalid_argument when 1000 draws all fail (config too thin).
ShapeSpec sample_shape(const SceneGenConfig& config, SceneRng& rng);

// Yaw uniform in [-pi, pi).
double sample_yaw(SceneRng& rng);

// Objects placed so far, with their world footprints, and the attempt budget.
class Placer {
 public:
  Placer(const TableSpec& table, const WorkspaceConfig& workspace,
         const SceneGenConfig& config);

  // Whether a footprint with this centroid respects check_layout's rules
  // against the objects placed so far.
  bool fits(const Polygon& footprint, Vec2 centroid) const;
  // Spends one attempt; adds the object when it fits and `accept` (if given)
  // approves its world footprint. Returns whether added.
  bool try_add(const ShapeSpec& shape, const Pose2& pose, bool target,
               const std::function<bool(const Polygon&)>& accept = {});
  // Tries up to `tries` random shapes and poses anywhere on the table.
  bool add_anywhere(SceneRng& rng, bool target, int tries,
                    const std::function<bool(const Polygon&)>& accept = {});
  // Counts a candidate rejected before try_add (e.g. no room for it).
  void reject() { ++attempts_; }
  // Drops every object (the attempt count is kept).
  void clear();
  bool exhausted() const { return attempts_ >= config_.max_attempts; }
  // Throws std::runtime_error: `what` scene of n objects did not fit.
  [[noreturn]] void fail(std::string_view what, int n_objects) const;

  const Scene& scene() const { return scene_; }
  const std::vector<Polygon>& footprints() const { return footprints_; }
  const TableSpec& table() const { return scene_.table; }
  const SceneGenConfig& config() const { return config_; }
  // The table shrunk by config.edge_clearance: where footprints may lie.
  Rect free_rect() const;
  // Moves the scene out, shuffling object order with `rng`.
  Scene take_shuffled(SceneRng& rng);

 private:
  WorkspaceConfig workspace_;
  SceneGenConfig config_;
  Scene scene_;
  std::vector<Polygon> footprints_;
  int attempts_ = 0;
};

}  // namespace flatslide::scenegen_detail
