#include "flatslide/bridge_io.h"

namespace flatslide {

UrArm::UrArm(const RobotConfig& config) : config_(config), watchdog_(config.limits) {}

MotionOutcome UrArm::execute(const ToolPath& path) {
  try {
    if (!link_) link_ = std::make_unique<UrLink>(config_);
    return execute_path(path, config_, *link_, watchdog_);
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
