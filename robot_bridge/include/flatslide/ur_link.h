// The TCP link to a UR controller: URScript out on the secondary interface
// (RobotConfig::script_port), the real-time state stream in
// (RobotConfig::state_port). Plain POSIX sockets; not thread-safe.
// Every failure throws UrLinkError naming the host, the port and the cause.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatslide/robot_config.h"
#include "flatslide/ur_state.h"

namespace flatslide {

class UrLinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class UrLink {
 public:
  // Connects both ports, each within connect_timeout (s).
  UrLink(const RobotConfig& config, double connect_timeout = 2.0);
  ~UrLink();
  UrLink(const UrLink&) = delete;
  UrLink& operator=(const UrLink&) = delete;

  void send_script(const std::string& script);
  // The next state packet within `timeout` (s); nullopt when none came.
  // Throws on a closed stream or a packet of another layout.
  std::optional<UrState> next_state(double timeout);

 private:
  std::string where(int port) const;
  std::string host_;
  int script_port_, state_port_;
  int script_fd_ = -1, state_fd_ = -1;
  std::vector<uint8_t> pending_;  // bytes of a packet not yet complete
};

}  // namespace flatslide
