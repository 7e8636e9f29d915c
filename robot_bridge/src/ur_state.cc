#include "flatslide/ur_state.h"

#include <cmath>
#include <cstring>

namespace flatslide {

namespace {

// Byte offsets of the 5.x real-time packet.
constexpr size_t kTime = 4, kToolActual = 444, kToolSpeed = 492, kToolTarget = 588;
constexpr size_t kRobotMode = 756, kSafetyMode = 812;

void put_double(std::vector<uint8_t>& out, size_t at, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 8; ++i) out[at + i] = static_cast<uint8_t>(bits >> (56 - 8 * i));
}

double get_double(const uint8_t* in, size_t at) {
  uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits = (bits << 8) | in[at + i];
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

void put_six(std::vector<uint8_t>& out, size_t at, const std::array<double, 6>& v) {
  for (int i = 0; i < 6; ++i) put_double(out, at + 8 * i, v[i]);
}

std::array<double, 6> get_six(const uint8_t* in, size_t at) {
  std::array<double, 6> v;
  for (int i = 0; i < 6; ++i) v[i] = get_double(in, at + 8 * i);
  return v;
}

}  // namespace

std::vector<uint8_t> encode_realtime(const UrState& s) {
  std::vector<uint8_t> out(kRealtimePacketSize, 0);
  const uint32_t n = kRealtimePacketSize;
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(n >> (24 - 8 * i));
  put_double(out, kTime, s.time);
  put_six(out, kToolActual, s.tool_actual);
  put_six(out, kToolSpeed, s.tool_speed);
  put_six(out, kToolTarget, s.tool_target);
  put_double(out, kRobotMode, s.robot_mode);
  put_double(out, kSafetyMode, s.safety_mode);
  return out;
}

std::optional<UrState> decode_realtime(const uint8_t* data, size_t size, std::string* error) {
  const auto fail = [&](std::string why) -> std::optional<UrState> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  if (size < 4) return fail("real-time packet of " + std::to_string(size) + " bytes: no size field");
  const uint32_t n = (uint32_t(data[0]) << 24) | (uint32_t(data[1]) << 16) |
                     (uint32_t(data[2]) << 8) | uint32_t(data[3]);
  if (n != kRealtimePacketSize || size != kRealtimePacketSize) {
    return fail("real-time packet says " + std::to_string(n) + " bytes and holds " +
                std::to_string(size) + "; only the UR software 5.x layout (1116) is supported");
  }
  UrState s;
  s.time = get_double(data, kTime);
  s.tool_actual = get_six(data, kToolActual);
  s.tool_speed = get_six(data, kToolSpeed);
  s.tool_target = get_six(data, kToolTarget);
  const double robot_mode = get_double(data, kRobotMode);
  const double safety_mode = get_double(data, kSafetyMode);
  bool finite = std::isfinite(s.time) && std::isfinite(robot_mode) && std::isfinite(safety_mode);
  for (double v : s.tool_actual) finite = finite && std::isfinite(v);
  if (!finite) return fail("real-time packet holds a non-finite time, pose or mode");
  s.robot_mode = static_cast<int>(robot_mode);
  s.safety_mode = static_cast<int>(safety_mode);
  return s;
}

}  // namespace flatslide
