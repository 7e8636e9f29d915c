// A fake UR controller for the bridge's tests and its simulated lab: real
// TCP sockets on loopback, a secondary-interface port that takes URScript
// (movel, stopl) and a real-time port that streams 5.x state packets at
// 125 Hz while a simulated tool moves toward the last movel's pose at its
// speed (no acceleration ramp, no joints). Faults on command: a silent
// stream, a protective stop, dropped connections, a tool slower than
// commanded, a tool off its path. The tool's trace (every 8 ms step it
// moved) is kept for the simulated lab to slide objects along.
#pragma once

#include <array>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flatslide {

class FakeUr {
 public:
  explicit FakeUr(std::array<double, 3> tool);  // the tool's start, base frame, m
  ~FakeUr();
  int script_port() const { return script_port_; }
  int state_port() const { return state_port_; }

  void silence(bool on) { silent_ = on; }
  void protective_stop() { protective_ = true; }
  void drop_connections() { drop_ = true; }
  void set_speed_factor(double f) { speed_factor_ = f; }  // 0: the tool stalls
  void set_offset_z(double dz) { offset_z_ = dz; }        // m, reported off the path

  std::vector<std::string> programs() const;  // every complete program received
  int stops() const { return stops_; }        // stopl commands received
  std::array<double, 3> tool() const;
  // The tool positions (base frame, m) since the last call, one per step it moved.
  std::vector<std::array<double, 3>> take_trace();
  static constexpr size_t kMaxTrace = 200000;  // 27 min of motion; later steps are not kept

 private:
  void run();
  void read_scripts(int fd);
  void step(double dt);
  void stream(int fd);

  int listen_script_ = -1, listen_state_ = -1;
  int script_port_ = 0, state_port_ = 0;
  std::atomic<bool> done_{false}, silent_{false}, protective_{false}, drop_{false};
  std::atomic<double> speed_factor_{1.0}, offset_z_{0.0};
  std::atomic<int> stops_{0};
  mutable std::mutex mu_;
  std::array<double, 3> tool_, target_;
  double speed_ = 0;
  std::string buffer_;
  std::vector<std::string> programs_;
  std::vector<std::array<double, 3>> trace_;
  double time_ = 0;
  std::thread thread_;
};

}  // namespace flatslide
