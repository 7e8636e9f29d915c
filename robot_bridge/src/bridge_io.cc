#include "flatslide/bridge_io.h"

#include <chrono>
#include <thread>

namespace flatslide {

UrArm::UrArm(const RobotConfig& config) : config_(config), watchdog_(config.limits) {}

MotionOutcome UrArm::execute(const ToolPath& path) {
  try {
    if (!link_) link_ = std::make_unique<UrLink>(config_);
    const MotionOutcome out = execute_path(path, config_, *link_, watchdog_);
    if (out.completed) std::this_thread::sleep_for(std::chrono::duration<double>(config_.perception.settle));
    return out;
  } catch (const UrLinkError& e) {
    link_.reset();  // reconnect on the next path
    watchdog_.trip(e.what());
    MotionOutcome out;
    out.stopped = true;
    out.reason = std::string("the link to the controller failed: ") + e.what();
    return out;
  }
}

}  // namespace flatslide
