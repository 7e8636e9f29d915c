// The bridge's two sides, behind small interfaces so that one episode loop
// drives the real lab and the simulated one: a camera that captures colour
// images, and an arm that runs checked tool paths.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "flatslide/motion_executor.h"
#include "flatslide/motion_watchdog.h"
#include "flatslide/robot_config.h"
#include "flatslide/tool_path.h"
#include "flatslide/ur_link.h"

namespace flatslide {

class Camera {
 public:
  virtual ~Camera() = default;
  // A BGR image (CV_8UC3); throws std::runtime_error naming the source when
  // none can be had.
  virtual cv::Mat capture() = 0;
};

class Arm {
 public:
  virtual ~Arm() = default;
  // Runs a path that passed check_path; returns how it ended.
  virtual MotionOutcome execute(const ToolPath& path) = 0;
  // False once the watchdog has stopped the arm, until reset_watchdog().
  virtual bool ready() const = 0;
  virtual void reset_watchdog() = 0;
};

// A UR controller over TCP (ur_link.h), watched by a MotionWatchdog; the
// link is opened on first use and again after it failed. After a completed
// path it waits perception.settle seconds for the objects to come to rest.
class UrArm : public Arm {
 public:
  explicit UrArm(const RobotConfig& config);
  MotionOutcome execute(const ToolPath& path) override;
  bool ready() const override { return !watchdog_.latched(); }
  void reset_watchdog() override { watchdog_.reset(); }

 private:
  RobotConfig config_;
  MotionWatchdog watchdog_;
  std::unique_ptr<UrLink> link_;
};

}  // namespace flatslide
