// The bridge driving a fake UR controller over real loopback sockets
// (fake_ur.h): a path runs to its end, and each fault stops it with a clear
// reason and no command outside the limits.
#include "flatslide/motion_executor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "flatslide/fake_ur.h"
#include "flatslide/app_config.h"
#include "flatslide/scenegen.h"
#include "flatslide/urscript.h"

namespace flatslide {
namespace {

class MotionExecutorTest : public ::testing::Test {
 protected:
  MotionExecutorTest() {
    config_.motion.move_speed = config_.motion.drag_speed = 0.25;  // quick tests
    config_.motion.move_accel = config_.motion.drag_accel = 1.0;
    config_.limits.state_timeout = 0.5;  // s: a loaded test machine may stall a thread 0.1 s
    scene_ = random_scene(app_.table, app_.sim.workspace, app_.scenes, 3, 1, 5);
    for (const ObjectSpec& o : scene_.objects) {
      ObjectState s;
      s.pose = o.pose;
      s.z = o.shape.thickness / 2;
      states_.push_back(s);
    }
    path_ = plan_tool_path(scene_, states_, app_.sim, config_.motion, {0, 0.06, 0.5});
    const std::array<double, 6> home = base_pose(config_.motion.retreat, config_);
    fake_ = std::make_unique<FakeUr>(std::array<double, 3>{home[0], home[1], home[2]});
    config_.host = "127.0.0.1";
    config_.script_port = fake_->script_port();
    config_.state_port = fake_->state_port();
    watchdog_ = std::make_unique<MotionWatchdog>(config_.limits);
  }

  // Runs `fault` on the fake 0.3 s into the path.
  MotionOutcome run_with(const std::function<void(FakeUr&)>& fault) {
    UrLink link(config_);
    std::thread t([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      fault(*fake_);
    });
    MotionOutcome out;
    try {
      out = execute_path(path_, config_, link, *watchdog_);
    } catch (...) {
      t.join();
      throw;
    }
    t.join();
    return out;
  }

  AppConfig app_;
  RobotConfig config_;
  Scene scene_;
  std::vector<ObjectState> states_;
  ToolPath path_;
  std::unique_ptr<FakeUr> fake_;
  std::unique_ptr<MotionWatchdog> watchdog_;
};

TEST_F(MotionExecutorTest, APathRunsMoveByMoveToItsEnd) {
  UrLink link(config_);
  const MotionOutcome out = execute_path(path_, config_, link, *watchdog_);
  EXPECT_TRUE(out.completed) << out.reason;
  EXPECT_EQ(out.moves_done, 5);
  EXPECT_EQ(fake_->programs().size(), 5u);
  const std::array<double, 6> home = base_pose(config_.motion.retreat, config_);
  EXPECT_NEAR(fake_->tool()[2], home[2], kArriveTolerance);
  EXPECT_EQ(fake_->stops(), 0);
}

TEST_F(MotionExecutorTest, ASilentStreamStopsTheArmAndLatches) {
  const MotionOutcome out = run_with([](FakeUr& f) { f.silence(true); });
  EXPECT_FALSE(out.completed);
  EXPECT_TRUE(out.stopped);
  EXPECT_NE(out.reason.find("limits.state_timeout"), std::string::npos) << out.reason;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_GE(fake_->stops(), 1);
  // Latched: the next path sends nothing until an operator resets.
  const size_t sent = fake_->programs().size();
  fake_->silence(false);
  UrLink link(config_);
  const MotionOutcome again = execute_path(path_, config_, link, *watchdog_);
  EXPECT_NE(again.reason.find("refused, nothing sent: the watchdog is latched"), std::string::npos);
  EXPECT_EQ(fake_->programs().size(), sent);
}

TEST_F(MotionExecutorTest, AProtectiveStopEndsTheEpisodeWithoutFurtherCommands) {
  const MotionOutcome out = run_with([](FakeUr& f) { f.protective_stop(); });
  EXPECT_FALSE(out.completed);
  EXPECT_FALSE(out.stopped);
  EXPECT_NE(out.reason.find("safety mode 3"), std::string::npos) << out.reason;
  EXPECT_TRUE(watchdog_->latched());
}

TEST_F(MotionExecutorTest, AStalledToolIsStoppedWhenItsMoveTakesTooLong) {
  const MotionOutcome out = run_with([](FakeUr& f) { f.set_speed_factor(0.0); });
  EXPECT_TRUE(out.stopped);
  EXPECT_NE(out.reason.find("did not arrive in time"), std::string::npos) << out.reason;
}

TEST_F(MotionExecutorTest, AToolOffItsPathIsStopped) {
  const MotionOutcome out = run_with([](FakeUr& f) { f.set_offset_z(0.03); });
  EXPECT_TRUE(out.stopped);
  EXPECT_NE(out.reason.find("limits.max_deviation"), std::string::npos) << out.reason;
}

TEST_F(MotionExecutorTest, ADroppedConnectionIsAnErrorNamingTheStream) {
  try {
    run_with([](FakeUr& f) { f.drop_connections(); });
    FAIL() << "no error";
  } catch (const UrLinkError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:"), std::string::npos) << e.what();
  }
}

TEST_F(MotionExecutorTest, APathOutsideTheLimitsSendsNothing) {
  ToolPath bad = path_;
  bad.moves[2].to[0] = 0.5;
  UrLink link(config_);
  const MotionOutcome out = execute_path(bad, config_, link, *watchdog_);
  EXPECT_NE(out.reason.find("refused, nothing sent: move 3 (drag)"), std::string::npos)
      << out.reason;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(fake_->programs().empty());
}

}  // namespace
}  // namespace flatslide
