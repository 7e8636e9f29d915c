#include "flatslide/motion_watchdog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flatslide {

double distance_to_segment(const std::array<double, 3>& p, const std::array<double, 3>& a,
                           const std::array<double, 3>& b) {
  double ab2 = 0, t = 0;
  for (int i = 0; i < 3; ++i) {
    ab2 += (b[i] - a[i]) * (b[i] - a[i]);
    t += (p[i] - a[i]) * (b[i] - a[i]);
  }
  t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double q = a[i] + t * (b[i] - a[i]) - p[i];
    d2 += q * q;
  }
  return std::sqrt(d2);
}

void MotionWatchdog::begin_move(const std::array<double, 3>& from,
                                const std::array<double, 3>& to, double now) {
  from_ = from;
  to_ = to;
  moving_ = true;
  if (last_packet_ < 0) last_packet_ = now;  // the timeout counts from the first move
}

WatchdogVerdict MotionWatchdog::latch(WatchdogVerdict v, std::string why) {
  if (!latched_) reason_ = std::move(why);
  latched_ = true;
  moving_ = false;
  return v;
}

WatchdogVerdict MotionWatchdog::on_state(const UrState& s, double now) {
  last_packet_ = now;
  const int m = s.safety_mode;
  if (m != static_cast<int>(UrSafetyMode::kNormal) && m != static_cast<int>(UrSafetyMode::kReduced)) {
    return latch(WatchdogVerdict::kEndEpisode,
                 "the controller reports safety mode " + std::to_string(m) + " (not normal)");
  }
  if (latched_) return WatchdogVerdict::kOk;
  if (moving_) {
    const std::array<double, 3> p = {s.tool_actual[0], s.tool_actual[1], s.tool_actual[2]};
    const double d = distance_to_segment(p, from_, to_);
    if (d > limits_.max_deviation) {
      char why[128];
      std::snprintf(why, sizeof why, "the tool is %.4f m from its move (limits.max_deviation %g)",
                    d, limits_.max_deviation);
      return latch(WatchdogVerdict::kStopArm, why);
    }
  }
  return WatchdogVerdict::kOk;
}

WatchdogVerdict MotionWatchdog::on_tick(double now) {
  if (latched_ || last_packet_ < 0) return WatchdogVerdict::kOk;
  if (now - last_packet_ > limits_.state_timeout) {
    char why[128];
    std::snprintf(why, sizeof why, "no state packet for %.3f s (limits.state_timeout %g)",
                  now - last_packet_, limits_.state_timeout);
    return latch(WatchdogVerdict::kStopArm, why);
  }
  return WatchdogVerdict::kOk;
}

void MotionWatchdog::reset() {
  latched_ = false;
  moving_ = false;
  reason_.clear();
  last_packet_ = -1;
}

}  // namespace flatslide
