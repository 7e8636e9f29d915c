// A slide as tool moves and URScript (tool_path.h, motion_safety.h,
// urscript.h): every program produced for a sweep of actions, extremes
// included, parses and keeps every limit; what breaks a limit produces no
// program and says why.
#include "flatslide/urscript.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>

#include "flatslide/app_config.h"
#include "flatslide/motion_safety.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

constexpr double kPi = std::numbers::pi;

struct Movel {
  std::array<double, 6> pose{};
  double a = 0, v = 0;
};

// Reads back the program's movel lines; fails the test on any other line.
std::vector<Movel> parse(const std::string& script) {
  static const std::regex line(
      R"(  movel\(p\[([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+)\], a=([0-9.e]+), v=([0-9.e]+)\))");
  std::vector<Movel> out;
  std::istringstream in(script);
  std::string l;
  std::getline(in, l);
  EXPECT_EQ(l, "def flatslide_slide():");
  while (std::getline(in, l) && l != "end") {
    std::smatch m;
    if (!std::regex_match(l, m, line)) {
      ADD_FAILURE() << "not a movel line: " << l;
      continue;
    }
    Movel mv;
    for (int i = 0; i < 6; ++i) mv.pose[i] = std::stod(m[i + 1]);
    mv.a = std::stod(m[7]);
    mv.v = std::stod(m[8]);
    out.push_back(mv);
  }
  EXPECT_EQ(l, "end");
  return out;
}

std::vector<ObjectState> states_of(const Scene& s) {
  std::vector<ObjectState> st(s.objects.size());
  for (size_t i = 0; i < st.size(); ++i) {
    st[i].pose = s.objects[i].pose;
    st[i].z = s.objects[i].shape.thickness / 2;
  }
  return st;
}

TEST(UrScriptTest, EveryProgramOfASweepParsesAndKeepsEveryLimit) {
  const AppConfig app;
  const RobotConfig rc;
  const SafetyLimits& l = rc.limits;
  int programs = 0, refused = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 9, 3, seed);
    const std::vector<ObjectState> states = states_of(scene);
    for (int k = 0; k < 9; ++k) {
      for (double d : {-1.0, 0.0, 0.01, 0.08, 0.15, 0.5, 10.0}) {
        for (double theta : {-kPi, -2.0, -0.7, 0.0, 0.9, kPi / 2, 2.6, kPi, 7.0}) {
          const ToolPath path = plan_tool_path(scene, states, app.sim, rc.motion, {k, d, theta});
          const UrProgram p = urscript_for(path, rc);
          if (!p.ok()) {
            ++refused;
            continue;
          }
          ++programs;
          const std::vector<Movel> moves = parse(p.script);
          ASSERT_EQ(moves.size(), 5u);
          for (const Movel& m : moves) {
            // Back to the table frame (the default calibration is a shift).
            const double x = m.pose[0] - rc.table.x, y = m.pose[1] - rc.table.y;
            const double z = m.pose[2] - rc.table.z;
            EXPECT_GE(x, l.box_x[0] - 1e-6);
            EXPECT_LE(x, l.box_x[1] + 1e-6);
            EXPECT_GE(y, l.box_y[0] - 1e-6);
            EXPECT_LE(y, l.box_y[1] + 1e-6);
            EXPECT_GE(z, std::max(l.z_min, path.object_top - l.max_press_depth) - 1e-6);
            EXPECT_LE(z, l.z_max + 1e-6);
            EXPECT_LE(std::hypot(m.pose[0], m.pose[1]), l.reach + 1e-6);
            EXPECT_GT(m.v, 0);
            EXPECT_LE(m.v, l.max_speed);
            EXPECT_LE(m.a, l.max_accel);
          }
          // The drag ends where the simulator's plan ends it.
          EXPECT_NEAR(moves[2].pose[0] - rc.table.x, path.plan.end.x, 1e-6);
          EXPECT_NEAR(moves[2].pose[1] - rc.table.y, path.plan.end.y, 1e-6);
        }
      }
    }
  }
  EXPECT_GT(programs, 1000);
  std::printf("programs %d, refused %d\n", programs, refused);
}

TEST(UrScriptTest, NonFiniteActionsProduceNoProgram) {
  const AppConfig app;
  const RobotConfig rc;
  const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 3, 1, 5);
  for (const SlideAction& a : {SlideAction{0, std::nan(""), 0.0}, SlideAction{0, 0.1, INFINITY},
                               SlideAction{7, 0.1, 0.0}}) {
    const UrProgram p = urscript_for(plan_tool_path(scene, states_of(scene), app.sim, rc.motion, a), rc);
    EXPECT_FALSE(p.ok());
    EXPECT_TRUE(p.script.empty());
    EXPECT_NE(p.error.find("no drag planned"), std::string::npos) << p.error;
  }
}

// Paths changed after planning (as a bug or a bad calibration would) are
// refused, naming the move and the limit.
TEST(UrScriptTest, AMoveBreakingALimitIsRefusedNamingMoveAndLimit) {
  const AppConfig app;
  const RobotConfig rc;
  const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 3, 1, 5);
  const ToolPath good = plan_tool_path(scene, states_of(scene), app.sim, rc.motion, {0, 0.05, 1.0});
  ASSERT_TRUE(urscript_for(good, rc).ok()) << urscript_for(good, rc).error;
  const auto refused = [&](auto change) {
    ToolPath p = good;
    change(p);
    return urscript_for(p, rc);
  };
  const UrProgram outside = refused([](ToolPath& p) { p.moves[2].to[1] = 0.30; });
  EXPECT_NE(outside.error.find("move 3 (drag): y 0.3000 m is outside limits.box_y"),
            std::string::npos) << outside.error;
  ASSERT_GE(good.object_top - 0.012, rc.limits.z_min);  // only the press depth is broken
  const UrProgram deep = refused([](ToolPath& p) { p.moves[1].to[2] = p.object_top - 0.012; });
  EXPECT_NE(deep.error.find("move 2 (descend)"), std::string::npos) << deep.error;
  EXPECT_NE(deep.error.find("max_press_depth"), std::string::npos) << deep.error;
  const UrProgram fast = refused([](ToolPath& p) { p.moves[2].speed = 1.0; });
  EXPECT_NE(fast.error.find("limits.max_speed"), std::string::npos) << fast.error;
  const UrProgram nan = refused([](ToolPath& p) { p.moves[4].to[0] = std::nan(""); });
  EXPECT_NE(nan.error.find("move 5 (retreat): a value is not finite"), std::string::npos);
  RobotConfig short_arm = rc;
  short_arm.limits.reach = 0.1;
  EXPECT_NE(urscript_for(good, short_arm).error.find("limits.reach"), std::string::npos);
}

TEST(UrScriptTest, TheToolPressesTheObjectsTopAndTheCalibrationMapsTheBase) {
  const AppConfig app;
  RobotConfig rc;
  const Scene scene = random_scene(app.table, app.sim.workspace, app.scenes, 3, 1, 5);
  const ToolPath p = plan_tool_path(scene, states_of(scene), app.sim, rc.motion, {1, 0.05, 0.3});
  ASSERT_TRUE(p.plan.ok);
  EXPECT_NEAR(p.object_top, scene.objects[1].shape.thickness, 1e-12);
  EXPECT_NEAR(p.moves[2].to[2], p.object_top - rc.motion.press_depth, 1e-12);
  EXPECT_STREQ(p.moves[0].phase, "approach");
  EXPECT_STREQ(p.moves[4].phase, "retreat");
  // The default calibration puts the base where the simulator's is.
  const Vec2 b = base_axis_in_table(rc.table);
  EXPECT_NEAR(b.x, app.sim.workspace.robot_base.x, 1e-12);
  EXPECT_NEAR(b.y, app.sim.workspace.robot_base.y, 1e-12);
  // A yawed calibration: the base axis maps to the base origin.
  rc.table = {0.1, 0.3, 0.02, 0.4};
  const Vec2 c = base_axis_in_table(rc.table);
  const std::array<double, 6> q = base_pose({c.x, c.y, 0.0}, rc);
  EXPECT_NEAR(q[0], 0.0, 1e-12);
  EXPECT_NEAR(q[1], 0.0, 1e-12);
  EXPECT_NEAR(q[2], 0.02, 1e-12);
}

}  // namespace
}  // namespace flatslide
