// One camera image to the scene the policy acts on: detect the tags,
// undistort their corners, fit the table homography on the table's tags,
// recover the camera centre from it, read each object's tag on its top and
// assemble the catalogue's objects into the simulator's Scene type. Every
// problem (too few table tags, a bad fit, a missing, duplicate or unknown
// tag, an object off the table) is reported, never guessed.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "flatslide/camera_model.h"
#include "flatslide/object_catalogue.h"
#include "flatslide/tag_perception.h"

namespace flatslide {

struct Perception {
  std::vector<TagCorners> tags;      // every tag seen, undistorted pixels
  TableHomography table;             // pixels -> table plane (m)
  cv::Vec3d camera_centre{0, 0, 0};  // m, table frame, from the homography
  std::vector<TagSighting> sightings;  // object tags, read on their tops
  PerceivedScene scene;
  bool ok() const { return table.ok() && scene.ok(); }
  // Every problem, for a log line ("; " between them); "" when ok().
  std::string error() const;
};

// `max_rms_m`: the homography's largest accepted residual (m).
Perception perceive(const cv::Mat& image, const CameraModel& camera, const ObjectCatalogue& catalogue,
                    const TableSpec& table, double max_rms_m);

}  // namespace flatslide
