#include "flatslide/sim_lab.h"

#include <algorithm>
#include <cmath>

#include "flatslide/motion_safety.h"
#include "flatslide/urscript.h"

namespace flatslide {

SimLab::SimLab(const EnvConfig& env, RobotConfig robot, std::vector<TableTag> table_tags, double time_scale)
    : world_(env), robot_(std::move(robot)), table_tags_(std::move(table_tags)) {
  const std::array<double, 6> home = base_pose(robot_.motion.retreat, robot_);
  controller_ = std::make_unique<FakeUr>(std::array<double, 3>{home[0], home[1], home[2]});
  controller_->set_speed_factor(time_scale);
  // The fake controller is a thread of this process: on a loaded machine it
  // may miss 0.1 s of its 125 Hz stream without any arm being at fault.
  robot_.limits.state_timeout = std::max(robot_.limits.state_timeout, kSimStateTimeout);
  robot_.perception.settle = 0;  // the world settles in its own physics
  robot_.host = "127.0.0.1";
  robot_.script_port = controller_->script_port();
  robot_.state_port = controller_->state_port();
  arm_ = std::make_unique<UrArm>(robot_);
}

const ObjectCatalogue& SimLab::reset(const Scene& scene) {
  world_.reset(scene);
  catalogue_ = catalogue_for_scene(scene, table_tags_);
  sim_camera_ = std::make_unique<SimCamera>(robot_.perception.camera, camera_setup(catalogue_, scene.table));
  return catalogue_;
}

cv::Mat SimLab::capture() {
  if (!sim_camera_) throw std::runtime_error("sim lab: capture before reset");
  cv::Mat image = sim_camera_->render(world_.states()), noisy;
  // A sensor's noise, std 2 grey levels (seeded: the same run twice gives
  // the same images).
  cv::Mat noise(image.size(), CV_16SC3);
  noise_.fill(noise, cv::RNG::NORMAL, 0, kSensorNoise);
  image.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(image, CV_8UC3);
  return image;
}

SlideAction SimLab::traced_slide(const std::vector<std::array<double, 3>>& trace_base) const {
  std::vector<std::array<double, 3>> trace;
  for (const auto& p : trace_base) trace.push_back(base_to_table(p, robot_.table));
  const std::vector<ObjectState>& states = world_.states();
  // Contact begins at the first sample below the top of an object it is
  // over (the tool may still be descending as the drag starts: the next
  // move is sent 2 mm before a move's end) and lasts while the tool stays
  // below that top.
  for (size_t i = 0; i < trace.size(); ++i) {
    const Vec2 a{trace[i][0], trace[i][1]};
    for (size_t k = 0; k < states.size(); ++k) {
      const ObjectSpec& o = world_.scene().objects[k];
      if (states[k].fell || trace[i][2] >= o.shape.thickness) continue;
      if (inner_clearance_convex(world_footprint(o.shape, states[k].pose), a) <= 0) continue;
      size_t last = i;
      while (last + 1 < trace.size() && trace[last + 1][2] < o.shape.thickness) ++last;
      const Vec2 b{trace[last][0], trace[last][1]};
      return {static_cast<int>(k), norm(b - a), std::atan2(b.y - a.y, b.x - a.x)};
    }
  }
  return {-1, 0, 0};
}

MotionOutcome SimLab::execute(const ToolPath& path) {
  controller_->take_trace();  // whatever moved before this path
  const MotionOutcome out = arm_->execute(path);
  last_slide_ = traced_slide(controller_->take_trace());
  if (!world_.done()) {
    // Pressing nothing is a wasted step, as a rejected slide is.
    world_.step(last_slide_.object >= 0 ? last_slide_ : SlideAction{0, 0, 0});
  }
  return out;
}

}  // namespace flatslide
