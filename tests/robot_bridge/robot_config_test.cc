// robot.yaml (flatslide/robot_config.h): the shipped file, errors that name
// file, line and key, and settings that contradict each other.
#include "flatslide/robot_config.h"

#include <gtest/gtest.h>

#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_robot_config(text, "r.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotConfigTest, TheShippedFileHoldsTheDefaults) {
  const RobotConfig c = load_robot_config(default_robot_config_path());
  const RobotConfig d;
  EXPECT_EQ(c.table.y, d.table.y);
  EXPECT_EQ(c.motion.press_depth, d.motion.press_depth);
  EXPECT_EQ(c.motion.retreat, d.motion.retreat);
  EXPECT_EQ(c.limits.box_y, d.limits.box_y);
  EXPECT_EQ(c.limits.max_speed, d.limits.max_speed);
  EXPECT_EQ(c.host, d.host);
  EXPECT_EQ(c.perception.camera.fx, d.perception.camera.fx);
  EXPECT_EQ(c.perception.camera.position, d.perception.camera.position);
  EXPECT_EQ(c.perception.camera.rotation, d.perception.camera.rotation);
  EXPECT_EQ(c.perception.max_table_rms, d.perception.max_table_rms);
  EXPECT_EQ(validate(d), "");
}

TEST(RobotConfigTest, ACameraThatCannotSeeTheTableIsRefused) {
  const std::string up = error_of("perception:\n  camera:\n    rotation: [0, 0, 0]\n");
  EXPECT_NE(up.find("r.yaml:"), std::string::npos) << up;
  EXPECT_NE(up.find("perception.camera"), std::string::npos) << up;
  EXPECT_NE(up.find("look down"), std::string::npos) << up;
  EXPECT_NE(error_of("perception:\n  camera:\n    distortion: [0, 0, 0]\n").find("list of 5"), std::string::npos);
  EXPECT_NE(error_of("perception:\n  camera:\n    cx: 5000\n").find("principal point"), std::string::npos);
}

TEST(RobotConfigTest, AnUnknownKeyNamesFileLineAndTheNearestKey) {
  const std::string e = error_of("limits:\n  max_sped: 0.2\n");
  EXPECT_NE(e.find("r.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("limits.max_sped"), std::string::npos) << e;
  EXPECT_NE(e.find("max_speed"), std::string::npos) << e;
}

TEST(RobotConfigTest, ASpeedAboveTheDriversCapIsOutOfRange) {
  const std::string e = error_of("limits:\n  max_speed: 5\n");
  EXPECT_NE(e.find("r.yaml:2: limits.max_speed: 5 is out of range"), std::string::npos) << e;
}

TEST(RobotConfigTest, MotionBeyondItsOwnLimitsIsRefused) {
  EXPECT_NE(error_of("motion:\n  drag_speed: 0.3\n").find("limits.max_speed"), std::string::npos);
  EXPECT_NE(error_of("motion:\n  press_depth: 0.01\n").find("limits.max_press_depth"),
            std::string::npos);
  EXPECT_NE(error_of("motion:\n  retreat: [0, 0.5, 0.1]\n").find("workspace box"),
            std::string::npos);
  EXPECT_NE(error_of("limits:\n  box_x: [0.2, -0.2]\n").find("low must be below high"),
            std::string::npos);
  EXPECT_NE(error_of("motion:\n  retreat: [0, 0.1]\n").find("list of 3"), std::string::npos);
}

}  // namespace
}  // namespace flatslide
