// Layout of the per-object feature vector (MaskRenderer::write_features).
// Fixed length kObjectFeatureSize floats per object; lengths in metres,
// areas in square metres, positions in the table frame, flags 0 or 1.
#pragma once

namespace flatslide {

enum ObjectFeature : int {
  kFeatX = 0,                   // m, centroid x
  kFeatY = 1,                   // m, centroid y
  kFeatSinYaw = 2,              // sin(yaw)
  kFeatCosYaw = 3,              // cos(yaw)
  kFeatCircumradius = 4,        // m, largest centroid-to-vertex distance
  kFeatArea = 5,                // m^2, footprint area
  kFeatThickness = 6,           // m
  kFeatTarget = 7,              // flag
  kFeatToXMin = 8,              // m, x - x_min: signed, positive inside the table
  kFeatToXMax = 9,              // m, x_max - x
  kFeatToYMin = 10,             // m, y - y_min
  kFeatToYMax = 11,             // m, y_max - y
  kFeatOverhang = 12,           // ObjectStatus::overhang_fraction
  kFeatOverhangXMin = 13,       // ObjectStatus::overhang_past, in Edge order
  kFeatOverhangXMax = 14,       //   (x_min, x_max, y_min, y_max)
  kFeatOverhangYMin = 15,
  kFeatOverhangYMax = 16,
  kFeatGraspable = 17,          // flag, ObjectStatus::graspable
  kFeatComInside = 18,          // flag, ObjectStatus::com_inside
  kFeatGoalDistance = 19,       // m, ObjectStatus::goal_distance, <= kFeatFarDistance
  kFeatBaseDistance = 20,       // m, centroid to WorkspaceConfig::robot_base
  kFeatReachRatio = 21,         // base distance / usable_reach()
  kFeatReachable = 22,          // flag, ObjectStatus::reachable
  kFeatFell = 23,               // flag
  kFeatEdgeGraspableXMin = 24,  // flags: table.graspable, in Edge order
  kFeatEdgeGraspableXMax = 25,
  kFeatEdgeGraspableYMin = 26,
  kFeatEdgeGraspableYMax = 27,
  kObjectFeatureSize = 28,
};

// m: goal distances (infinite without graspable edges) are capped here.
inline constexpr double kFeatFarDistance = 1.0;

}  // namespace flatslide
