// The simulated lab the bridge is tested in: a generated scene's objects as
// an object catalogue (object i carries tag first_tag + i, the largest that
// fits its top), and what the simulated camera must print for a catalogue.
#pragma once

#include <vector>

#include "flatslide/object_catalogue.h"
#include "flatslide/sim_camera.h"

namespace flatslide {

inline constexpr int kFirstSceneTag = 10;  // tag ids below are the table's
inline constexpr double kMaxObjectTag = 0.03;  // m, black square side
inline constexpr double kTagClearance = 0.002;  // m, printed tag to footprint edge

// Throws std::invalid_argument naming the object when no tag fits on it.
ObjectCatalogue catalogue_for_scene(const Scene& scene, const std::vector<TableTag>& table_tags);

// The camera's view of `catalogue` (objects in catalogue order) on `table`.
SimCameraSetup camera_setup(const ObjectCatalogue& catalogue, const TableSpec& table);

}  // namespace flatslide
