// The bridge closed around the simulated lab: camera -> perception ->
// decision -> URScript over loopback TCP -> fake arm -> MuJoCo -> camera.
#include "flatslide/bridge_episode.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "flatslide/app_config.h"
#include "flatslide/bridge_log.h"
#include "flatslide/expert.h"
#include "flatslide/scene_file.h"
#include "flatslide/sim_lab.h"
#include "flatslide/sim_suites.h"

namespace flatslide {
namespace {

const std::vector<TableTag> kTableTags = {
    {0, {-0.23, -0.19}, 0.05}, {1, {0.23, -0.19}, 0.05}, {2, {0.23, 0.19}, 0.05}, {3, {-0.23, 0.19}, 0.05}};

class SimLoopTest : public ::testing::Test {
 protected:
  SimLoopTest() : app_(load_app_config(default_app_config_path())) {
    setup_.env = {app_.sim, app_.task, app_.reward};
    setup_.table = app_.table;
    lab_ = std::make_unique<SimLab>(setup_.env, setup_.robot, kTableTags, 20.0);
    scene_ = load_suite_file(repository_root() + "/deploy/suites/r3.yaml").scenes.at(0);
    dir_ = std::filesystem::temp_directory_path() / ("flatslide_sim_loop_" + std::to_string(getpid()));
  }
  ~SimLoopTest() override { std::filesystem::remove_all(dir_); }

  AppConfig app_;
  BridgeSetup setup_;
  std::unique_ptr<SimLab> lab_;
  Scene scene_;
  std::filesystem::path dir_;
  ScriptedExpert expert_;
};

TEST_F(SimLoopTest, TheExpertSolvesAnR3SceneThroughCameraAndArm) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  SlideEnv twin(setup_.env);
  BridgeLog log(dir_.string(), true);
  const EpisodeReport r = run_bridge_episode(*lab_, *lab_, policy_actor(expert_), twin, c, setup_, "r3_0", &log);
  log.episode("r3_0", r);
  EXPECT_TRUE(r.success) << r.end << ": " << r.reason;
  EXPECT_GE(r.actions, 1);
  // The world agrees with the bridge's judgement.
  EXPECT_TRUE(lab_->world().status().all_targets_graspable);
  // One movel program per move of each path, each within the limits.
  EXPECT_EQ(lab_->controller().programs().size(), 5u * r.actions);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "r3_0_step0.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "r3_0_step0_masks.png"));
  std::ifstream jsonl(dir_ / "steps.jsonl");
  int lines = 0;
  for (std::string line; std::getline(jsonl, line);) ++lines;
  EXPECT_EQ(lines, r.actions + 2);  // each step sent, the final judgement, the episode
}

// Returns the lab's first image at every capture.
class FrozenCamera : public Camera {
 public:
  explicit FrozenCamera(Camera& real) : real_(real) {}
  cv::Mat capture() override {
    if (frame_.empty()) frame_ = real_.capture();
    return frame_.clone();
  }

 private:
  Camera& real_;
  cv::Mat frame_;
};

TEST_F(SimLoopTest, AFrozenCameraIsRefusedAfterTheFirstSlide) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  SlideEnv twin(setup_.env);
  FrozenCamera frozen(*lab_);
  const EpisodeReport r = run_bridge_episode(frozen, *lab_, policy_actor(expert_), twin, c, setup_, "frozen", nullptr);
  EXPECT_EQ(r.end, "perception");
  EXPECT_NE(r.reason.find("did not change"), std::string::npos) << r.reason;
  EXPECT_EQ(r.actions, 1);
}

TEST_F(SimLoopTest, DryRunSendsNothing) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  SlideEnv twin(setup_.env);
  setup_.mode = BridgeMode::kDryRun;
  const EpisodeReport r = run_bridge_episode(*lab_, *lab_, policy_actor(expert_), twin, c, setup_, "dry", nullptr);
  EXPECT_EQ(r.end, "dry_run");
  EXPECT_NE(r.reason.find("nothing sent"), std::string::npos) << r.reason;
  EXPECT_TRUE(lab_->controller().programs().empty());
}

TEST_F(SimLoopTest, StepModeSendsOnlyWhatTheOperatorConfirms) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  SlideEnv twin(setup_.env);
  setup_.mode = BridgeMode::kStep;
  std::string asked;
  setup_.confirm = [&](const std::string& action) {
    asked = action;
    return false;
  };
  const EpisodeReport r = run_bridge_episode(*lab_, *lab_, policy_actor(expert_), twin, c, setup_, "step", nullptr);
  EXPECT_EQ(r.end, "operator");
  EXPECT_NE(asked.find("slide object"), std::string::npos) << asked;
  EXPECT_TRUE(lab_->controller().programs().empty());
}

TEST_F(SimLoopTest, APolicyOutputOutsideItsBoundsIsRefused) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  SlideEnv twin(setup_.env);
  for (const double bad : {std::nan(""), 5.0}) {
    const Actor broken = [bad](const SlideEnv&, uint64_t) {
      AgentAction a;
      a.slide = {0, bad, 0.3};
      return a;
    };
    const EpisodeReport r = run_bridge_episode(*lab_, *lab_, broken, twin, c, setup_, "bad", nullptr);
    EXPECT_EQ(r.end, "refused");
    EXPECT_NE(r.reason.find("policy:"), std::string::npos) << r.reason;
  }
  EXPECT_TRUE(lab_->controller().programs().empty());
}

TEST_F(SimLoopTest, AnObjectWithoutItsTagIsReportedNotGuessed) {
  const ObjectCatalogue& c = lab_->reset(scene_);
  ObjectCatalogue missing = c;
  missing.objects[1].tag = 99;  // the catalogue names a tag no object carries
  SlideEnv twin(setup_.env);
  const EpisodeReport r = run_bridge_episode(*lab_, *lab_, policy_actor(expert_), twin, missing, setup_, "tag", nullptr);
  EXPECT_EQ(r.end, "perception");
  EXPECT_NE(r.reason.find("tag 11 is in no catalogue entry"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("(tag 99) is not seen"), std::string::npos) << r.reason;
  EXPECT_TRUE(lab_->controller().programs().empty());
}

TEST(SuiteTallyTest, TheJsonCountsEachWayAnEpisodeEnded) {
  SuiteTally t;
  t.suite = "r9";
  t.episodes = 4;
  t.successes = 1;
  t.actions = 10;
  t.ends = {{"fell", 1}, {"refused", 2}, {"success", 1}};
  EXPECT_EQ(t.json(), "\"success_r9\": 25.0, \"actions_r9\": 2.50, "
                      "\"ends_r9\": {\"fell\": 1, \"refused\": 2, \"success\": 1}");
  EXPECT_EQ(SuiteTally{}.json(), "\"success_\": 0.0, \"actions_\": 0.00, \"ends_\": {}");
}

}  // namespace
}  // namespace flatslide
