// The robot bridge's settings (deploy/config/robot.yaml): where the table is
// in the UR3's base frame, how a slide becomes a tool path, and the safety
// limits every command is checked against before it is sent.
// Frames: "table" is the simulator's (origin at the table's centre, z up,
// z = 0 on the table surface); "base" is the UR3's base frame. Metres,
// radians, seconds.
#pragma once

#include <array>
#include <string>

#include "flatslide/camera_model.h"

namespace flatslide {

// The table frame's origin and yaw in the base frame (calibration):
//   p_base = Rz(yaw) p_table + (x, y, z)
struct TableInBase {
  double x = 0.0;
  double y = 0.24;   // the simulator's robot base sits 0.24 m behind the table centre
  double z = 0.0;    // table surface height in the base frame
  double yaw = 0.0;
};

struct MotionConfig {
  double approach_height = 0.03;  // m, tool above the object's top before and after a slide
  double press_depth = 0.004;     // m, commanded tool z below the object's top while dragging
  double move_speed = 0.10;       // m/s, tool speed of approach, descent, lift and retreat
  double move_accel = 0.5;        // m/s^2
  double drag_speed = 0.05;       // m/s, tool speed along the drag
  double drag_accel = 0.5;        // m/s^2
  // Where the tool waits out of the camera's view between slides, table frame.
  std::array<double, 3> retreat = {0.0, -0.21, 0.15};
  // Tool orientation, base frame, axis-angle (rx, ry, rz): tool z pointing down.
  std::array<double, 3> tool_rotation = {3.14159265358979, 0.0, 0.0};
};

// Every waypoint and every speed is checked against these; a command that
// breaks one is never sent.
struct SafetyLimits {
  // The workspace box, table frame: the table (40 x 32 cm by default) plus
  // 2 cm, and the strip toward the robot base where the tool retreats.
  std::array<double, 2> box_x = {-0.22, 0.22};  // m
  std::array<double, 2> box_y = {-0.23, 0.18};  // m
  double z_min = -0.002;        // m, lowest tool z, table frame (0 = the table surface)
  double z_max = 0.25;          // m, highest tool z, table frame
  double max_speed = 0.25;      // m/s, tool speed cap
  double max_accel = 1.2;       // m/s^2, tool acceleration cap
  double max_press_depth = 0.008;  // m, deepest commanded press below an object's top
  double reach = 0.48;          // m, farthest tool position from the base's z axis (x, y)
  // Watchdog (motion_watchdog.h): stop the arm when the state stream is
  // silent this long, or the actual tool strays this far from its move.
  double state_timeout = 0.1;   // s (the stream runs at 125 Hz: 12 packets)
  double max_deviation = 0.01;  // m
};

// The top camera and what perception accepts.
struct PerceptionConfig {
  CameraModel camera;             // intrinsics, distortion, pose in the table frame (calibration)
  double max_table_rms = 0.003;   // m, the table homography's largest residual
  double settle = 0.5;            // s, wait after a slide before the next image
};

struct RobotConfig {
  TableInBase table;
  PerceptionConfig perception;
  MotionConfig motion;
  SafetyLimits limits;
  std::string host = "192.168.1.10";  // the UR controller
  int script_port = 30002;            // secondary interface: URScript in
  int state_port = 30003;             // real-time interface: state out
};

// deploy/config/robot.yaml.
std::string default_robot_config_path();
// Throws ConfigError ("file:line: key: what") on a bad key, type or value,
// or settings that contradict each other.
RobotConfig load_robot_config(const std::string& path);
RobotConfig parse_robot_config(const std::string& text, const std::string& name_for_errors);
// "" when consistent, else what is wrong (key names included).
std::string validate(const RobotConfig& c);

}  // namespace flatslide
