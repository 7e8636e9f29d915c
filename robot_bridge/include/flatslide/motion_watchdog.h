// The bridge's watchdog over the controller's state stream (ur_state.h),
// pure logic on times the caller passes (s, any monotonic clock):
//   - the stream silent longer than limits.state_timeout: stop the arm;
//   - the actual tool farther than limits.max_deviation from the straight
//     move in progress (base frame): stop the arm;
//   - a protective, safeguard or emergency stop, a violation or a fault
//     reported by the controller: the episode ends (the arm is stopped
//     already; nothing more is sent).
// A stop latches: motion stays refused until an operator calls reset().
#pragma once

#include <array>
#include <string>

#include "flatslide/robot_config.h"
#include "flatslide/ur_state.h"

namespace flatslide {

enum class WatchdogVerdict {
  kOk,
  kStopArm,      // send stopl, latch, refuse motion
  kEndEpisode,   // the controller stopped the arm itself; latch
};

class MotionWatchdog {
 public:
  explicit MotionWatchdog(const SafetyLimits& limits) : limits_(limits) {}

  // A straight move from `from` to `to` (base frame, m) starts at `now`.
  void begin_move(const std::array<double, 3>& from, const std::array<double, 3>& to, double now);
  void end_move() { moving_ = false; }
  // Every state packet received.
  WatchdogVerdict on_state(const UrState& s, double now);
  // Periodically, packet or not (catches a silent stream).
  WatchdogVerdict on_tick(double now);

  bool latched() const { return latched_; }
  const std::string& reason() const { return reason_; }  // why it latched
  // The caller's own stop (e.g. a move that never arrived): latches.
  void trip(std::string why) { latch(WatchdogVerdict::kStopArm, std::move(why)); }
  void reset();  // the operator's reset: motion allowed again

 private:
  WatchdogVerdict latch(WatchdogVerdict v, std::string why);

  SafetyLimits limits_;
  std::array<double, 3> from_{}, to_{};
  bool moving_ = false;
  bool latched_ = false;
  double last_packet_ = -1;  // s; < 0: none yet
  std::string reason_;
};

// m, from p to the segment [a, b].
double distance_to_segment(const std::array<double, 3>& p, const std::array<double, 3>& a,
                           const std::array<double, 3>& b);

}  // namespace flatslide
