// The real-time packet (ur_state.h) and the watchdog over it
// (motion_watchdog.h).
#include "flatslide/ur_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flatslide/motion_watchdog.h"

namespace flatslide {
namespace {

UrState running_at(double x, double y, double z) {
  UrState s;
  s.time = 12.5;
  s.tool_actual = {x, y, z, 3.14159, 0.0, 0.0};
  s.robot_mode = kUrRobotModeRunning;
  s.safety_mode = static_cast<int>(UrSafetyMode::kNormal);
  return s;
}

TEST(UrStateTest, EncodeDecodeRoundTripsAtTheDocumentedOffsets) {
  UrState s = running_at(0.1, 0.25, 0.04);
  s.tool_speed = {0.05, 0, 0, 0, 0, 0};
  const std::vector<uint8_t> p = encode_realtime(s);
  ASSERT_EQ(p.size(), 1116u);
  EXPECT_EQ(p[0], 0x00);  // size field, big-endian 1116 = 0x045c
  EXPECT_EQ(p[2], 0x04);
  EXPECT_EQ(p[3], 0x5c);
  EXPECT_EQ(p[444], 0x3f);  // tool x = 0.1: a big-endian double starting 0x3fb9...
  EXPECT_EQ(p[445], 0xb9);
  std::string error;
  const std::optional<UrState> d = decode_realtime(p.data(), p.size(), &error);
  ASSERT_TRUE(d) << error;
  EXPECT_EQ(d->time, 12.5);
  EXPECT_EQ(d->tool_actual, s.tool_actual);
  EXPECT_EQ(d->tool_speed, s.tool_speed);
  EXPECT_EQ(d->robot_mode, kUrRobotModeRunning);
  EXPECT_EQ(d->safety_mode, 1);
}

TEST(UrStateTest, OtherLayoutsAndBadNumbersAreRefused) {
  std::vector<uint8_t> p = encode_realtime(running_at(0, 0.2, 0.1));
  std::string error;
  EXPECT_FALSE(decode_realtime(p.data(), 812, &error));  // an old layout's length
  EXPECT_NE(error.find("5.x"), std::string::npos) << error;
  p[2] = 0x03;  // size field says 860
  EXPECT_FALSE(decode_realtime(p.data(), p.size(), &error));
  EXPECT_NE(error.find("says 860 bytes"), std::string::npos) << error;
  UrState bad = running_at(0, 0.2, 0.1);
  bad.tool_actual[2] = std::nan("");
  const std::vector<uint8_t> q = encode_realtime(bad);
  EXPECT_FALSE(decode_realtime(q.data(), q.size(), &error));
  EXPECT_NE(error.find("non-finite"), std::string::npos) << error;
  EXPECT_FALSE(decode_realtime(q.data(), 2, &error));
}

TEST(MotionWatchdogTest, ASilentStreamStopsTheArmAndLatchesUntilReset) {
  SafetyLimits l;
  MotionWatchdog w(l);
  w.begin_move({0, 0.2, 0.05}, {0.1, 0.2, 0.05}, 10.0);
  EXPECT_EQ(w.on_state(running_at(0.0, 0.2, 0.05), 10.008), WatchdogVerdict::kOk);
  EXPECT_EQ(w.on_tick(10.008 + 0.09), WatchdogVerdict::kOk);
  EXPECT_EQ(w.on_tick(10.008 + 0.11), WatchdogVerdict::kStopArm);
  EXPECT_TRUE(w.latched());
  EXPECT_NE(w.reason().find("limits.state_timeout"), std::string::npos) << w.reason();
  w.reset();
  EXPECT_FALSE(w.latched());
}

TEST(MotionWatchdogTest, AToolStrayingFromItsMoveStopsTheArm) {
  SafetyLimits l;
  MotionWatchdog w(l);
  w.begin_move({0, 0.2, 0.05}, {0.1, 0.2, 0.05}, 0.0);
  EXPECT_EQ(w.on_state(running_at(0.05, 0.209, 0.05), 0.01), WatchdogVerdict::kOk);  // 9 mm off
  EXPECT_EQ(w.on_state(running_at(0.05, 0.2, 0.062), 0.02), WatchdogVerdict::kStopArm);
  EXPECT_NE(w.reason().find("0.0120 m from its move"), std::string::npos) << w.reason();
  // Past the move's end counts from the end point.
  MotionWatchdog v(l);
  v.begin_move({0, 0.2, 0.05}, {0.1, 0.2, 0.05}, 0.0);
  EXPECT_EQ(v.on_state(running_at(0.115, 0.2, 0.05), 0.01), WatchdogVerdict::kStopArm);
}

TEST(MotionWatchdogTest, AProtectiveStopEndsTheEpisode) {
  SafetyLimits l;
  MotionWatchdog w(l);
  w.begin_move({0, 0.2, 0.05}, {0.1, 0.2, 0.05}, 0.0);
  UrState s = running_at(0.02, 0.2, 0.05);
  s.safety_mode = static_cast<int>(UrSafetyMode::kProtectiveStop);
  EXPECT_EQ(w.on_state(s, 0.01), WatchdogVerdict::kEndEpisode);
  EXPECT_TRUE(w.latched());
  EXPECT_NE(w.reason().find("safety mode 3"), std::string::npos);
  s.safety_mode = static_cast<int>(UrSafetyMode::kReduced);
  EXPECT_EQ(MotionWatchdog(l).on_state(s, 0.0), WatchdogVerdict::kOk);
}

TEST(MotionWatchdogTest, DistanceToASegment) {
  EXPECT_NEAR(distance_to_segment({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance_to_segment({2, 0, 0}, {0, 0, 0}, {1, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance_to_segment({0, 0, 3}, {0, 0, 0}, {0, 0, 0}), 3.0, 1e-12);
}

}  // namespace
}  // namespace flatslide
