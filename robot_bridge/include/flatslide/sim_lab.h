// The simulated lab, for running the bridge without a robot: MuJoCo's
// table is the world (a SlideEnv), the simulated top camera looks at it,
// and a fake UR controller (fake_ur.h) on loopback TCP takes the bridge's
// URScript through the same UrArm as the real robot. After each path the
// world slides the object the tool pressed along the drag the tool traced
// (from where the tool first went below the top of the object it was over
// to where it came up again) and settles; the pusher does not follow the
// tool continuously. Its images carry a sensor's noise.
#pragma once

#include <memory>
#include <vector>

#include "flatslide/bridge_io.h"
#include "flatslide/camera_model.h"
#include "flatslide/env.h"
#include "flatslide/fake_ur.h"
#include "flatslide/sim_camera.h"
#include "flatslide/sim_world.h"

namespace flatslide {

inline constexpr double kSimStateTimeout = 1.0;  // s, the watchdog's stream timeout in the lab
inline constexpr double kSensorNoise = 2.0;      // grey levels, std of the simulated camera's noise

class SimLab : public Camera, public Arm {
 public:
  // The camera is robot.perception.camera; `time_scale`: the fake tool
  // moves this many times faster than commanded (1 = real time).
  SimLab(const EnvConfig& env, RobotConfig robot, std::vector<TableTag> table_tags, double time_scale);

  // A new episode on `scene`; its catalogue (object i carries tag 10 + i).
  const ObjectCatalogue& reset(const Scene& scene);
  cv::Mat capture() override;
  MotionOutcome execute(const ToolPath& path) override;
  bool ready() const override { return arm_->ready(); }
  void reset_watchdog() override { arm_->reset_watchdog(); }

  const SlideEnv& world() const { return world_; }
  FakeUr& controller() { return *controller_; }
  // The slide the last path made in the world (object -1: it pressed nothing).
  const SlideAction& last_slide() const { return last_slide_; }

 private:
  SlideAction traced_slide(const std::vector<std::array<double, 3>>& trace) const;

  SlideEnv world_;
  RobotConfig robot_;
  std::vector<TableTag> table_tags_;
  ObjectCatalogue catalogue_;
  std::unique_ptr<FakeUr> controller_;
  std::unique_ptr<UrArm> arm_;
  std::unique_ptr<SimCamera> sim_camera_;
  SlideAction last_slide_;
  cv::RNG noise_{1};
};

}  // namespace flatslide
