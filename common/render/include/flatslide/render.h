// Top-down pictures of a scene, drawn with OpenCV only (no OpenGL).
//
// The picture shows, in the table frame seen from above (x to the right,
// y up): the table, its graspable edges (green), the camera region (dashed),
// the robot base and the arc of its usable reach, every object as a filled
// polygon (targets purple, obstacles blue-grey, fallen objects faded and
// crossed) with its index, optional pusher paths as arrows and target slide
// corridors, a title strip, and in the bottom margin a 10 cm scale bar and
// a colour key.
// Thread-safety: pure functions.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide {

// One pusher drag, start to end, table frame, metres.
struct PusherPath {
  Vec2 start;
  Vec2 end;
};

struct RenderOptions {
  double px_per_m = 1200;       // scale, pixels per metre
  int margin_px = 28;           // border around the drawn region; holds scale bar and legend
  WorkspaceConfig workspace;    // robot base, reach, camera region
  bool show_robot = true;       // robot base and reach arc (also widens the view)
  bool show_camera_region = true;
  std::string title;            // drawn on a strip above the picture; "" = no strip
  std::vector<PusherPath> paths;
  // fallen[i] marks scene.objects[i] as fallen; shorter vectors mean "not fallen".
  std::vector<bool> fallen;
  bool show_indices = true;
  // Outline each target's slide corridors toward the graspable edges
  // (slide_corridor of scenegen.h), to see why a scene is challenging.
  bool show_corridors = false;
  // A colour key (target, obstacle, graspable edge) in the bottom margin.
  bool show_legend = true;
};

// Maps table-frame metres to pixels for one scene and option set.
struct RenderView {
  Rect region;            // metres, the table-frame region drawn
  double px_per_m = 0;
  int margin_px = 0;
  int title_px = 0;       // height of the title strip
  cv::Size size;          // image size in pixels
  // Pixel coordinates (x right, y down) of a table-frame point.
  cv::Point2d to_pixel(Vec2 p) const;
};

// The view render_scene uses: the union of the table, the camera region (if
// shown) and the robot base (if shown), plus margins and the title strip.
// Throws std::invalid_argument when px_per_m <= 0 or the image would exceed
// 8000 px a side.
RenderView make_view(const Scene& scene, const RenderOptions& options);

// Draws the scene into a new 8-bit BGR image of size make_view(...).size.
cv::Mat render_scene(const Scene& scene, const RenderOptions& options = {});

// Colours used (BGR), exposed so tests and legends agree with the picture.
inline const cv::Scalar kTargetColour{170, 60, 150};    // purple
inline const cv::Scalar kObstacleColour{160, 130, 95};  // blue-grey
inline const cv::Scalar kTableColour{200, 226, 240};    // light wood
inline const cv::Scalar kEdgeColour{60, 170, 40};       // graspable edge, green

}  // namespace flatslide
