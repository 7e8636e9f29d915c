#include "flatslide/perception.h"

namespace flatslide {

std::string Perception::error() const {
  if (!table.ok()) return "table: " + table.error;
  std::string all;
  for (const std::string& p : scene.problems) all += (all.empty() ? "" : "; ") + p;
  return all;
}

Perception perceive(const cv::Mat& image, const CameraModel& camera, const ObjectCatalogue& catalogue,
                    const TableSpec& table, double max_rms_m) {
  Perception p;
  p.tags = undistorted(detect_tags(image), camera.K(), camera.distortion);
  p.table = fit_table_homography(p.tags, catalogue.table_tags, max_rms_m);
  if (!p.table.ok()) return p;
  p.camera_centre = flatslide::camera_centre(p.table, camera.K());
  p.sightings = object_sightings(p.tags, catalogue, p.table, &p.camera_centre);
  p.scene = assemble_scene(p.sightings, catalogue, table);
  return p;
}

}  // namespace flatslide
