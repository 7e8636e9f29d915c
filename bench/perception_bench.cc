// perception_bench: the robot bridge's perception on images the simulated
// camera renders of the evaluation suites' scenes, clean and degraded
// (noise, blur, dim and bright light). Figures: tag pose errors against the
// rendered truth, the share of object tags found, the IoU of the image's
// own object mask against the true footprints (1 mm top view of the camera
// region), the time from image to perceived scene, and from image to the
// first URScript program (perceive, decide through the twin, plan, check).
// See --help.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "flatslide/app_config.h"
#include "flatslide/bridge_policy.h"
#include "flatslide/cli.h"
#include "flatslide/expert.h"
#include "flatslide/motion_safety.h"
#include "flatslide/tool_path.h"
#include "flatslide/train_settings.h"
#include "flatslide/urscript.h"
#include "flatslide/image_masks.h"
#include "flatslide/perception.h"
#include "flatslide/scene_file.h"
#include "flatslide/sim_world.h"

namespace flatslide {
namespace {

struct Options {
  std::vector<std::string> suites = {"r3", "r6", "r9", "c3", "c6", "c9"};
  int scenes = 10;          // per suite
  std::string png;          // "": no pictures
  uint64_t seed = 1;        // the degradations' noise
  double plane = 1.0;       // the top view's plane, as a fraction of the scene's mean object thickness
  std::string checkpoint;   // the deciding policy; "" = the scripted expert
};

// What turns a perceived scene into the first program: the policy through
// its twin, the tool path, the safety check, the URScript.
struct Commander {
  AppConfig app = load_app_config(default_app_config_path());
  RobotConfig robot;
  SlideEnv twin{EnvConfig{app.sim, app.task, app.reward}};
  ScriptedExpert expert;
  std::unique_ptr<Agent> agent;
  Actor actor;

  explicit Commander(const std::string& checkpoint) {
    if (checkpoint.empty()) {
      actor = policy_actor(expert);
      return;
    }
    const TrainSettings s = load_train_settings(checkpoint_train_settings_path(checkpoint, ""));
    agent = make_agent(s.agent_config(), s.observation, app.sim.workspace, app.task, app.sim.primitive);
    agent->load(std::filesystem::path(checkpoint) / "agent");
    actor = agent_actor(*agent);
  }
  // True when a program came out (false: refused or nothing to do).
  bool command(const PerceivedScene& seen) {
    const Decision d = decide(twin, actor, seen, 1);
    if (!d.ok) return false;
    const ToolPath path = plan_tool_path(seen.scene, seen.states, app.sim, robot.motion, d.slide);
    if (!path.plan.ok || !check_path(path, robot).empty()) return false;
    return !urscript_for(path, robot).script.empty();
  }
};

const char* const kConditions[] = {"clean", "noise", "blur", "dim", "bright"};

cv::Mat degrade(const cv::Mat& clean, const std::string& condition, cv::RNG& rng) {
  cv::Mat out;
  if (condition == "noise") {  // sensor noise, std 8 grey levels per channel
    cv::Mat noise(clean.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0, 8);
    clean.convertTo(out, CV_16SC3);
    out += noise;
    out.convertTo(out, CV_8UC3);
  } else if (condition == "blur") {  // defocus, std 1.5 px
    cv::GaussianBlur(clean, out, cv::Size(0, 0), 1.5);
  } else if (condition == "dim") {
    clean.convertTo(out, -1, 0.5, 0);
  } else if (condition == "bright") {  // saturating highlights
    clean.convertTo(out, -1, 1.4, 20);
  } else {
    out = clean;
  }
  return out;
}

struct Figures {
  std::vector<double> position_mm, yaw_deg, iou, latency_ms, command_ms;
  int tags = 0, found = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / v.size();
}

void score(const Perception& p, const Scene& truth, Figures& f) {
  f.tags += static_cast<int>(truth.objects.size());
  for (size_t i = 0; i < p.scene.scene.objects.size(); ++i) {
    const Pose2& g = p.scene.scene.objects[i].pose;
    const Pose2& t = truth.objects.at(p.scene.tags[i] - kFirstSceneTag).pose;
    ++f.found;
    f.position_mm.push_back(1e3 * std::hypot(g.x - t.x, g.y - t.y));
    f.yaw_deg.push_back(std::abs(std::remainder(g.yaw - t.yaw, 2 * std::numbers::pi)) * 180 / std::numbers::pi);
  }
}

void run_scene(const Scene& scene, const ObjectCatalogue& lab, const CameraModel& camera, const Options& o,
               const std::string& name, std::map<std::string, Figures>& figures, cv::RNG& rng,
               Commander& commander) {
  const ObjectCatalogue c = catalogue_for_scene(scene, lab.table_tags);
  SimCamera sim(camera, camera_setup(c, scene.table));
  std::vector<ObjectState> states(scene.objects.size());
  for (size_t i = 0; i < states.size(); ++i) states[i].pose = scene.objects[i].pose;
  const cv::Mat clean = sim.render(states);
  TopView view;
  view.window = WorkspaceConfig{}.camera_region;
  view.plane_z = o.plane * mean_top(scene);
  const cv::Mat truth_mask = footprint_mask(scene, states, view);
  for (const char* condition : kConditions) {
    const cv::Mat image = degrade(clean, condition, rng);
    Figures& f = figures[condition];
    const auto t0 = std::chrono::steady_clock::now();
    const Perception p = perceive(image, camera, c, scene.table, 0.003);
    f.latency_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (p.ok() && commander.command(p.scene)) {
      f.command_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    if (!p.table.ok()) {
      f.tags += static_cast<int>(scene.objects.size());
      continue;
    }
    score(p, scene, f);
    const cv::Mat seen = segment_objects(top_view(image, p.table, p.camera_centre, view), view, scene.table, c.table_tags);
    f.iou.push_back(mask_iou(seen, truth_mask));
    if (!o.png.empty() && std::string(condition) != "bright") {
      cv::imwrite(o.png + "/" + name + "_" + condition + ".png", image);
      cv::imwrite(o.png + "/" + name + "_" + condition + "_mask.png", seen * 255);
      cv::imwrite(o.png + "/" + name + "_truth_mask.png", truth_mask * 255);
    }
  }
}

int run(const Options& o) {
  const ObjectCatalogue lab = load_catalogue(repository_root() + "/deploy/config/objects.yaml");
  const CameraModel camera;
  std::map<std::string, Figures> figures;
  cv::RNG rng(o.seed);
  Commander commander(o.checkpoint);
  for (const std::string& suite : o.suites) {
    const Suite s = load_suite_file(repository_root() + "/deploy/suites/" + suite + ".yaml");
    const int n = std::min<int>(o.scenes, static_cast<int>(s.scenes.size()));
    for (int i = 0; i < n; ++i) run_scene(s.scenes[i], lab, camera, o, suite + "_" + std::to_string(i), figures, rng, commander);
    std::printf("%s: %d scenes\n", suite.c_str(), n);
  }
  Figures all;
  for (const char* condition : kConditions) {
    const Figures& f = figures[condition];
    std::printf("%-6s tags found %d/%d, position error mean %.2f p95 %.2f mm, yaw p95 %.2f deg, mask IoU %.3f, "
                "image to scene p50 %.1f ms\n",
                condition, f.found, f.tags, mean(f.position_mm), percentile(f.position_mm, 0.95),
                percentile(f.yaw_deg, 0.95), mean(f.iou), percentile(f.latency_ms, 0.5));
    for (auto [to, from] : {std::pair{&all.position_mm, &f.position_mm}, {&all.yaw_deg, &f.yaw_deg},
                            {&all.latency_ms, &f.latency_ms}, {&all.command_ms, &f.command_ms}}) {
      to->insert(to->end(), from->begin(), from->end());
    }
    all.tags += f.tags;
    all.found += f.found;
  }
  const Figures& clean = figures["clean"];
  std::printf("{\"position_error_mm_mean\": %.3f, \"position_error_mm_p95\": %.3f, \"yaw_error_deg_p95\": %.3f, "
              "\"mask_iou\": %.4f, \"tag_detection_rate\": %.4f, \"perceive_ms_p50\": %.2f, \"perceive_ms_p99\": %.2f, "
              "\"position_error_mm_p95_clean\": %.3f, \"tag_detection_rate_clean\": %.4f, \"images\": %zu, "
              "\"latency_ms_p50\": %.2f, \"latency_ms_p99\": %.2f, \"commands\": %zu}\n",
              mean(all.position_mm), percentile(all.position_mm, 0.95), percentile(all.yaw_deg, 0.95), mean(clean.iou),
              all.tags ? double(all.found) / all.tags : 0.0, percentile(all.latency_ms, 0.5),
              percentile(all.latency_ms, 0.99), percentile(clean.position_mm, 0.95),
              clean.tags ? double(clean.found) / clean.tags : 0.0, all.latency_ms.size(),
              percentile(all.command_ms, 0.5), percentile(all.command_ms, 0.99), all.command_ms.size());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("perception_bench",
                "The robot bridge's perception on simulated-camera images of the suites' scenes\n"
                "(deploy/config/objects.yaml's table tags, CameraModel's default camera), clean\n"
                "and degraded. Last line: one JSON object.");
  p.option("--suites", o.suites, "r3,c3,...", "suite names (deploy/suites/<name>.yaml)");
  p.option("--scenes", o.scenes, "N", "scenes per suite").min(1);
  p.option("--png", o.png, "DIR", "also write the images and image masks there (the folder must exist)");
  p.option("--seed", o.seed, "N", "seed of the image noise");
  p.option("--checkpoint", o.checkpoint, "RUN/checkpoint", "the policy deciding for the latency figures (default: the scripted expert)");
  p.option("--plane", o.plane, "F", "the mask's top view on the plane F x the mean object thickness above the table");
  return cli::run_main(p, argc, argv, [&] { return run(o); });
}
