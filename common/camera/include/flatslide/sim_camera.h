// The simulated top camera: MuJoCo 2.2 renders a scene offscreen (EGL,
// surfaceless Mesa; no display, no GPU needed) from a CameraModel's pose,
// with a tag36h11 AprilTag printed on each object's top and at the table's
// tag points, as the robot bridge's perception sees the lab's table. A
// visual model only: objects are placed where the states say (no physics).
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "flatslide/camera_model.h"
#include "flatslide/scene.h"
#include "flatslide/task.h"

namespace flatslide {

// A tag is printed with one white cell around its 8-cell black square: the
// printed side over the black square's.
inline constexpr double kTagPrintMargin = 10.0 / 8.0;

// A printed tag: its id, the side of its black square (m; a white margin of
// one cell is printed around it), and where it sits.
struct ObjectTagPrint {
  int id = -1;              // -1: this object carries no tag
  double size = 0.02;       // m
  Pose2 in_body;            // centre and yaw in the object's body frame (m, rad)
};
struct TableTagPrint {
  int id = 0;
  double size = 0.05;       // m
  Vec2 at;                  // centre, table frame (m); printed with yaw 0, at z = 0
};

struct SimCameraSetup {
  Scene scene;
  std::vector<ObjectTagPrint> object_tags;  // one per scene object
  std::vector<TableTagPrint> table_tags;
};

class SimCamera {
 public:
  // Throws std::runtime_error naming what failed: a camera MuJoCo cannot
  // render (it needs fx == fy, the principal point at the image centre and
  // no distortion), no EGL display, a model that does not compile.
  SimCamera(const CameraModel& camera, const SimCameraSetup& setup);
  ~SimCamera();
  SimCamera(const SimCamera&) = delete;
  SimCamera& operator=(const SimCamera&) = delete;

  // A BGR image (CV_8UC3, camera.height x camera.width) of the objects at
  // `states` (one per scene object; a fallen one is not drawn).
  cv::Mat render(const std::vector<ObjectState>& states);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The largest tag (side of its black square, m, at most max_size) centred
// on the footprint's centroid that stays inside the footprint at any yaw,
// with margin_m clear of its edges; 0 when none fits.
double fitting_tag_size(const ShapeSpec& shape, double max_size, double margin_m);

}  // namespace flatslide
