// Object masks from the camera image itself, for the operator to compare
// with the masks the catalogue's poses give (a wrong catalogue entry, an
// untagged object or a tag on the wrong object shows as disagreement): the
// image warped to a top view of a table-frame window, then every pixel whose
// colour is far from both the table's and the background's (each the median
// of its own area) is an object pixel. The top view is taken on the plane
// z = plane_z (m): on the plane of the objects' tops (their mean
// thickness) the tops lie on their footprints and only the side walls the
// camera sees show, as a rim (mask IoU 0.97 there, 0.91 on the table plane:
// deploy/bench.sh perception --plane F).
#pragma once

#include <opencv2/core.hpp>

#include "flatslide/object_catalogue.h"
#include "flatslide/scene.h"
#include "flatslide/task.h"
#include "flatslide/tag_perception.h"

namespace flatslide {

struct TopView {
  Rect window;          // table frame, m; row 0 at y_max, column 0 at x_min
  int width = 500;      // px
  int height = 420;     // px
  double plane_z = 0;   // m, the plane the view is taken on
};

// The image (BGR, undistorted) seen from above; `camera` is the camera
// centre the homography implies (camera_centre()).
cv::Mat top_view(const cv::Mat& image, const TableHomography& h, const cv::Vec3d& camera,
                 const TopView& view);

// CV_8U 0/1 object pixels of a top view of `table` (TableSpec::rect() in the
// same frame); the table's own tags (their printed squares, 6 cm where the
// size is unknown) are left out, and holes are filled (flat objects have
// none). `min_distance`: the colour distance (BGR) from the table's and the
// background's that makes an object pixel, as a fraction of the table
// colour's length (so that it holds under dimmer or brighter light).
cv::Mat segment_objects(const cv::Mat& top, const TopView& view, const TableSpec& table,
                        const std::vector<TableTag>& table_tags, double min_distance = 0.2);

// The footprints of the objects at `states` in the same top view (CV_8U
// 0/1, the masks module's pixel rule): the mask the catalogue's poses give.
cv::Mat footprint_mask(const Scene& scene, const std::vector<ObjectState>& states, const TopView& view);

// The plane of the objects' tops for a top view: their mean thickness (m).
double mean_top(const Scene& scene);

// |a AND b| / |a OR b| of two 0/1 masks of one size; 1 when both are empty.
double mask_iou(const cv::Mat& a, const cv::Mat& b);

}  // namespace flatslide
