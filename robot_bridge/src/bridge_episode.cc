#include "flatslide/bridge_episode.h"

#include <chrono>
#include <cstdio>
#include <numbers>

#include "flatslide/bridge_log.h"
#include "flatslide/motion_safety.h"
#include "flatslide/perception.h"

namespace flatslide {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

EpisodeReport ended(EpisodeReport r, const char* end, std::string reason) {
  r.end = end;
  r.reason = std::move(reason);
  return r;
}

std::string describe(const Decision& d, const PerceivedScene& s) {
  char b[160];
  std::snprintf(b, sizeof b, "slide object %d (tag %d) %.1f cm at %.0f deg", d.slide.object,
                s.tags.at(d.slide.object), 100 * d.slide.distance, d.slide.angle * 180 / std::numbers::pi);
  return b;
}

// A camera's sensor noise changes every pixel's value somewhere between
// two frames: an image identical to the one before a slide is a frozen
// camera or a stale frame, never the table after the slide.
bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return !a.empty() && a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// After an action, an object no longer seen or with its centroid off the
// table has fallen (or is falling); before any, it is a perception problem.
bool left_the_table(const Perception& p, int step) {
  if (step == 0 || !p.table.ok()) return false;
  for (const std::string& problem : p.scene.problems) {
    if (problem.find("is not seen") != std::string::npos || problem.find("off the table") != std::string::npos) {
      return true;
    }
  }
  return false;
}

}  // namespace

EpisodeReport run_bridge_episode(Camera& camera, Arm& arm, const Actor& act, SlideEnv& twin,
                                 const ObjectCatalogue& catalogue, const BridgeSetup& setup,
                                 const std::string& episode, BridgeLog* log) {
  EpisodeReport r;
  const TableSpec& table = setup.table;
  cv::Mat before_action;  // the image the last slide was decided on
  for (int step = 0;; ++step) {
    if (setup.stop && setup.stop()) return ended(r, "stopped", "stop requested");
    StepRecord rec;
    rec.episode = episode;
    rec.step = step;
    const cv::Mat image = camera.capture();
    if (same_image(before_action, image)) {
      return ended(r, "perception", "the image did not change after the slide: a frozen camera or a stale frame");
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Perception p = perceive(image, setup.robot.perception.camera, catalogue, table,
                                  setup.robot.perception.max_table_rms);
    rec.perceive_ms = ms_since(t0);
    rec.image = &image;
    rec.perception = &p;
    rec.catalogue = &catalogue;
    auto finish = [&](const char* end, std::string why) {
      rec.outcome = end;
      if (log) log->step(rec);
      return ended(r, end, std::move(why));
    };
    if (!p.ok()) {
      return finish(left_the_table(p, step) ? "fell" : "perception", p.error());
    }
    const TaskStatus status = evaluate_task(p.scene.scene, p.scene.states, setup.env.sim.workspace, setup.env.task);
    if (status.all_targets_graspable && !status.any_fell) {
      r.success = true;
      return finish("success", "every target is graspable");
    }
    if (r.actions >= setup.env.task.max_steps) return finish("step_limit", "no success within the step limit");
    const auto t1 = std::chrono::steady_clock::now();
    const Decision d = decide(twin, act, p.scene, setup.seed + static_cast<uint64_t>(step));
    rec.decide_ms = ms_since(t1);
    rec.decision = &d;
    if (!d.ok) return finish("refused", "policy: " + d.error);
    const ToolPath path = plan_tool_path(p.scene.scene, p.scene.states, setup.env.sim, setup.robot.motion, d.slide);
    rec.path = &path;
    rec.check = path.plan.ok ? check_path(path, setup.robot) : "plan: " + path.plan.rejected_reason;
    if (!rec.check.empty()) return finish("refused", rec.check);
    if (setup.mode == BridgeMode::kDryRun) return finish("dry_run", describe(d, p.scene) + "; nothing sent");
    if (setup.mode == BridgeMode::kStep && !(setup.confirm && setup.confirm(describe(d, p.scene)))) {
      return finish("operator", "the operator declined " + describe(d, p.scene));
    }
    if (!arm.ready()) return finish("motion", "the arm's watchdog is latched; an operator must reset it");
    const MotionOutcome out = arm.execute(path);
    before_action = image;
    ++r.actions;
    rec.outcome = out.completed ? "sent" : "motion: " + out.reason;
    if (log) log->step(rec);
    if (!out.completed) return ended(r, "motion", out.reason);
  }
}

}  // namespace flatslide
