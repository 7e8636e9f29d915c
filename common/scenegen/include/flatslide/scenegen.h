// Seeded scene generators: random clutter and "challenging" (boxed-in)
// scenes, the paper's r3/r6/r9 and c3/c6/c9 (section 5.2). Pure geometry,
// no physics. Frames and units: the table frame of geometry.h, metres and
// radians.
//
// Determinism: the same arguments and seed give the same scene, bit for bit,
// on any platform (SceneRng uses explicit transforms of std::mt19937_64).
// Thread-safety: all functions are pure; safe to call concurrently.
#pragma once

#include <cstdint>
#include <string>

#include "flatslide/scene.h"
#include "flatslide/scenegen_config.h"
#include "flatslide/scenegen_rng.h"
#include "flatslide/sim_config.h"

namespace flatslide {

// --- Layout rules shared by both generators --------------------------------
//
// A generated scene's layout is valid when:
//  * every shape passes validate_shape and its kind is in config.shapes,
//    sizes in [size_min, size_max], thickness in [thickness_min, thickness_max];
//  * every footprint lies inside the table rectangle shrunk by
//    config.edge_clearance on every side;
//  * no two footprints come closer than config.min_gap
//    (too_close(a, b, min_gap) is false for every pair);
//  * every object's centroid is within workspace.usable_reach() of
//    workspace.robot_base.
// Returns "" when valid, otherwise a sentence naming the object and the rule.
// Whether two convex footprints may be closer than `gap` metres: their
// bounding rectangles come within `gap` AND convex_overlap(a, b, gap). Every
// pair truly closer than `gap` is caught; a pair reported may in rare corner
// cases be up to a little farther apart (the separating-axis test with a
// margin checks edge normals only).
bool too_close(const Polygon& a, const Polygon& b, double gap);

std::string check_layout(const Scene& scene, const WorkspaceConfig& workspace,
                         const SceneGenConfig& config);

// --- Random scenes -----------------------------------------------------------

// `n_objects` objects, `n_targets` of them targets (target indices are random),
// shapes drawn uniformly from config.shapes with sizes uniform in
// [size_min, size_max] (resampled until validate_shape accepts them),
// thickness uniform in [thickness_min, thickness_max], yaw uniform in
// [-pi, pi), centroid uniform over the table; placed by rejection sampling
// so that check_layout holds.
// Throws std::invalid_argument for bad counts or config, std::runtime_error
// (naming n and the table size) when config.max_attempts candidate poses
// were not enough.
Scene random_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                   const SceneGenConfig& config, int n_objects, int n_targets,
                   uint64_t seed);
// The same, drawing from a caller's generator (advances it).
Scene random_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                   const SceneGenConfig& config, int n_objects, int n_targets,
                   SceneRng& rng);

// --- Challenging scenes ------------------------------------------------------
//
// Definition. The slide corridor of a target toward a graspable edge E (with
// outward normal n, the edge being the line n·p = c) is the region its
// footprint F sweeps when translated along n until its leading point reaches
// the edge: hull(F ∪ (F + d n)) with d = c - max_{p in F} n·p. A corridor is
// blocked when it intersects (convex_overlap, margin 0) the footprint of at
// least one NON-target object; another target does not count.
// A scene is challenging when it has at least one target and a graspable
// edge, and every corridor of every target toward every graspable edge is
// blocked. A target already touching or past an edge (d <= 0) has a free
// path there, so such a scene is not challenging.
bool is_challenging(const Scene& scene);

// The corridor above for a footprint (table frame) and an edge. Returns the
// footprint's convex hull itself when d <= 0.
Polygon slide_corridor(const TableSpec& table, const Polygon& footprint, Edge edge);

// Whether the corridor of object `target` toward `edge` is blocked by a
// non-target object. With core_fraction = 0 this is is_challenging's test;
// with core_fraction in (0, 1) the target's footprint is first shrunk
// (inset_convex) by that fraction of its inradius about the centroid, so
// only an obstacle reaching that far into the corridor's middle counts.
// Precondition: valid index, 0 <= core_fraction < 1.
bool corridor_blocked(const Scene& scene, int target, Edge edge, double core_fraction = 0);

struct ChallengeOptions {
  // Targets are placed so that between their footprint and each graspable
  // edge's clearance line there are at least this many metres, room for a
  // blocker.
  double min_corridor_room = 0.055;
  // Blocker candidates tried for one corridor before the scene restarts.
  int blocker_tries = 60;
  // The generator counts a corridor as blocked only by an obstacle reaching
  // the core corridor (corridor_blocked's core_fraction), so blockers cut
  // through the corridor's middle instead of grazing its side.
  double core_fraction = 0.5;
};

// `n_objects` objects, `n_targets` targets. Targets are placed first (with
// corridor room), then for every still-unblocked corridor a non-target blocker
// is placed inside it, in front of the target; the remaining non-targets go
// anywhere. The result satisfies check_layout and is_challenging. Object order
// is shuffled, so targets are not always first.
// Throws std::invalid_argument for bad counts or config (including no target,
// no graspable edge, or no non-target to block with),
// std::runtime_error (naming n and the table size) when config.max_attempts
// candidate poses were not enough.
Scene challenging_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                        const SceneGenConfig& config, int n_objects, int n_targets,
                        uint64_t seed, const ChallengeOptions& options = {});
Scene challenging_scene(const TableSpec& table, const WorkspaceConfig& workspace,
                        const SceneGenConfig& config, int n_objects, int n_targets,
                        SceneRng& rng, const ChallengeOptions& options = {});


}  // namespace flatslide
