// Random clutter scenes (the paper's r3/r6/r9): rejection sampling.
#include "placement.h"

namespace flatslide {

namespace {
// Candidate poses for one object before the whole scene restarts (a crowded
// early layout can leave no room for the last objects).
constexpr int kTriesPerObject = 300;
}  // namespace

Scene random_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                   const SceneGenConfig& config, int n_objects, int n_targets,
                   SceneRng& rng) {
  scenegen_detail::validate_request(config, n_objects, n_targets);
  scenegen_detail::Placer placer(table, workspace, config);
  while (!placer.exhausted()) {
    placer.clear();
    bool placed_all = true;
    // Targets first; take_shuffled then mixes them among the obstacles.
    for (int i = 0; i < n_objects && placed_all; ++i) {
      placed_all = placer.add_anywhere(rng, /*target=*/i < n_targets, kTriesPerObject);
    }
    if (placed_all) return placer.take_shuffled(rng);
  }
  placer.fail("random", n_objects);
}

Scene random_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                   const SceneGenConfig& config, int n_objects, int n_targets,
                   uint64_t seed) {
  SceneRng rng(seed);
  return random_scene(table, workspace, config, n_objects, n_targets, rng);
}

}  // namespace flatslide
