// The UR controller's real-time state packet (port 30003, UR software 5.x:
// 1116 bytes, big-endian; ../shared/notes/ur-robot-interfaces.md): the
// fields the bridge reads, and an encoder for the fake controller of the
// tests. Other layouts (CB3 3.x, 1.8) are refused by their size.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flatslide {

inline constexpr size_t kRealtimePacketSize = 1116;  // UR software 5.x

// Safety modes as the controller reports them (UR's SafetyMode).
enum class UrSafetyMode {
  kNormal = 1, kReduced = 2, kProtectiveStop = 3, kRecovery = 4, kSafeguardStop = 5,
  kSystemEmergencyStop = 6, kRobotEmergencyStop = 7, kViolation = 8, kFault = 9,
};
inline constexpr int kUrRobotModeRunning = 7;

struct UrState {
  double time = 0;                        // s since the controller started
  std::array<double, 6> tool_actual{};    // base frame: x, y, z (m), rx, ry, rz (axis-angle)
  std::array<double, 6> tool_speed{};     // m/s, rad/s
  std::array<double, 6> tool_target{};
  int robot_mode = 0;
  int safety_mode = 0;
};

// 1116 bytes: the size field, then every double at its 5.x offset (the
// fields not listed in UrState are zero).
std::vector<uint8_t> encode_realtime(const UrState& s);
// nullopt (with the reason) unless `size` bytes are one 5.x packet whose size
// field says 1116 and whose fields are finite.
std::optional<UrState> decode_realtime(const uint8_t* data, size_t size, std::string* error);

}  // namespace flatslide
