// The MuJoCo XML of SimCamera's visual model and the tag textures it names
// (PNG bytes, for MuJoCo's virtual file system). Private to flatslide_camera.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "flatslide/sim_camera.h"

namespace flatslide::camera_detail {

struct CameraXml {
  std::string xml;
  std::vector<std::pair<std::string, std::vector<unsigned char>>> files;  // name, PNG bytes
};

// Bodies "object_<i>" are mocap bodies (one per scene object, in order);
// the camera is "top".
CameraXml camera_xml(const CameraModel& camera, const SimCameraSetup& setup);

}  // namespace flatslide::camera_detail
