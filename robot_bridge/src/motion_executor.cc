#include "flatslide/motion_executor.h"

#include <chrono>
#include <cmath>

#include "flatslide/motion_safety.h"
#include "flatslide/urscript.h"

namespace flatslide {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::array<double, 3> xyz(const std::array<double, 6>& p) { return {p[0], p[1], p[2]}; }

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

MotionOutcome stop(UrLink& link, MotionOutcome out, std::string reason) {
  out.stopped = true;
  out.reason = std::move(reason);
  link.send_script(kStopScript);
  return out;
}

}  // namespace

MotionOutcome execute_path(const ToolPath& path, const RobotConfig& config, UrLink& link,
                           MotionWatchdog& watchdog) {
  MotionOutcome out;
  if (const std::string e = check_path(path, config); !e.empty()) {
    out.reason = "refused, nothing sent: " + e;
    return out;
  }
  if (watchdog.latched()) {
    out.reason = "refused, nothing sent: the watchdog is latched (" + watchdog.reason() + ")";
    return out;
  }
  const std::optional<UrState> first = link.next_state(config.limits.state_timeout);
  if (!first) return stop(link, out, "no state packet before the first move");
  std::array<double, 3> from = xyz(first->tool_actual);
  for (const ToolMove& m : path.moves) {
    const std::array<double, 3> to = xyz(base_pose(m.to, config));
    // A move may take its trapezoid's time twice over, plus a second.
    const double deadline = now_s() + 2 * (distance(from, to) / m.speed + m.speed / m.accel) + 1;
    watchdog.begin_move(from, to, now_s());
    link.send_script(move_program(m, config));
    for (;;) {
      const std::optional<UrState> s = link.next_state(config.limits.state_timeout / 4);
      const WatchdogVerdict v = s ? watchdog.on_state(*s, now_s()) : watchdog.on_tick(now_s());
      if (v == WatchdogVerdict::kStopArm) return stop(link, out, watchdog.reason());
      if (v == WatchdogVerdict::kEndEpisode) {
        out.reason = watchdog.reason();
        return out;
      }
      if (s && distance(xyz(s->tool_actual), to) < kArriveTolerance) break;
      if (now_s() > deadline) {
        watchdog.trip("move " + std::to_string(out.moves_done + 1) + " (" + m.phase +
                      ") did not arrive in time");
        return stop(link, out, watchdog.reason());
      }
    }
    watchdog.end_move();
    from = to;
    ++out.moves_done;
  }
  out.completed = true;
  return out;
}

}  // namespace flatslide
