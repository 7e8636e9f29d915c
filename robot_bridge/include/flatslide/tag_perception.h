// From a camera image of the table to table-frame tag poses: tag36h11
// detection (OpenCV 4.6's aruco, DICT_APRILTAG_36h11, contour corner
// refinement: 0.5-0.7 px corner error on 20-40 px tags,
// ../shared/notes/rendering-and-perception.md), the homography from image
// pixels to the table plane fitted on the table's own tags, refitted every
// frame, and each object tag's centre and yaw through it. Images are
// undistorted by the caller (the camera's intrinsics).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "flatslide/object_catalogue.h"

namespace flatslide {

// One tag in the image: its corners in the marker's own order (top-left,
// top-right, bottom-right, bottom-left as printed), pixels.
struct TagCorners {
  int id = 0;
  std::array<cv::Point2d, 4> corners;
};

// Every tag36h11 tag found in a grey or BGR image.
std::vector<TagCorners> detect_tags(const cv::Mat& image);

struct TableHomography {
  cv::Matx33d pixel_to_table = cv::Matx33d::eye();  // table frame, m
  double rms_m = 0;         // residual at the table tags' centres
  int tags = 0;             // table tags used
  std::string error;        // why there is none (too few tags, residual too large)
  bool ok() const { return error.empty(); }
};

// Fitted on the table tags seen (at least 4): on their four corners where
// the catalogue gives their size, else on their centres; refused when the
// RMS residual exceeds max_rms_m.
TableHomography fit_table_homography(const std::vector<TagCorners>& seen,
                                     const std::vector<TableTag>& table_tags, double max_rms_m);

// The camera centre (table frame, m) that a homography of an undistorted
// image implies, given the camera's intrinsic matrix.
cv::Vec3d camera_centre(const TableHomography& h, const cv::Matx33d& K);

// The tags with their corners undistorted (pixels of the ideal pinhole
// with the same K).
std::vector<TagCorners> undistorted(const std::vector<TagCorners>& tags, const cv::Matx33d& K,
                                    const std::array<double, 5>& distortion);

// Table-frame point of an image pixel.
Vec2 to_table(const TableHomography& h, cv::Point2d pixel);
// Along the rays from the camera centre (table frame, m): the map from the
// point seen at height from_z to the point on the same ray at height to_z,
// as a 3x3 affine of table-frame (x, y, 1): a scaling about the camera's foot.
cv::Matx33d along_ray(const cv::Vec3d& camera_centre, double from_z, double to_z);

// The pixel a table-frame point (m, z above the table) is seen at, given
// the camera centre the homography implies (camera_centre()).
cv::Point2d to_pixel(const TableHomography& h, const cv::Vec3d& camera_centre, const cv::Vec3d& point);

// Each tag not on the table as a table-frame pose: its centre (the corners'
// intersection of diagonals, mapped) and the yaw of its top edge, left to
// right (the tag's x axis). With the camera centre, a catalogued object's
// tag is read on its top, `thickness` above the table (a tag 15 mm up,
// 20 cm off the camera's axis 0.8 m above, would read 4 mm off on the
// table plane); without it, or for a tag in no entry, on the table plane.
std::vector<TagSighting> object_sightings(const std::vector<TagCorners>& seen,
                                          const ObjectCatalogue& catalogue,
                                          const TableHomography& h,
                                          const cv::Vec3d* camera_centre = nullptr);

}  // namespace flatslide
