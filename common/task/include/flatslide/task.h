// The task's judgement of a scene: overhang, graspability, success,
// failure, and the reward (the paper's eq. 8 and its extra reward, 4.3).
// Pure geometry on poses: no physics here.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "flatslide/scene.h"
#include "flatslide/sim_config.h"

namespace flatslide {

struct TaskConfig {
  // A target is graspable past an edge when at least this fraction of its
  // footprint area lies beyond that graspable edge.
  double min_overhang_fraction = 0.2;
  // ... and its centre of mass is at least this far inside the table (m).
  double com_margin = 0.005;
  int max_steps = 15;               // actions per episode before failure
};

// How the extra reward's distances d1, d2 are read (section 4.3; reward.h).
//   own_goal (ours): target i's distance to its own goal (the nearest
//     graspable placement) at episode start and after the step; a fallen
//     target never counts.
//   toward_t1 (the paper's text, literally): target i's distance to T1's
//     goal position T_1g (T1's centroid after the step that made it
//     graspable), from i's start position p_i and from its position p'_i
//     after that step; a fallen target counts like any other.
enum class ExtraReading { kOwnGoal, kTowardT1 };
inline constexpr std::array<ExtraReading, 2> kAllExtraReadings = {ExtraReading::kOwnGoal,
                                                                  ExtraReading::kTowardT1};
inline std::string_view extra_reading_name(ExtraReading r) {
  return r == ExtraReading::kOwnGoal ? "own_goal" : "toward_t1";
}

struct RewardConfig {
  bool sparse = true;               // -1 per step unless the step succeeds
  bool extra = true;                // the extra reward r_e = n_t / n_0
  double extra_weight = 1.0;        // r = r_sparse + extra_weight * r_e
  // Paid (as -fall_penalty) on the step an object falls, on top of the
  // sparse -1. Ours, not the paper's: a fall ends the episode, so with the
  // sparse reward alone dropping an object is the cheapest way out of an
  // episode (-1 against up to -max_steps), and an agent learns exactly that.
  // The default equals the default max_steps: a fall costs as much as
  // running out of time. 0 switches it off.
  double fall_penalty = 15.0;
  // Potential-based shaping (ours, after Ng, Harada and Russell 1999):
  // r_shape = Phi(s') - Phi(s), Phi(s) = -shaping_weight * sum over targets
  // of min(goal distance, shaping_cap) (shaping_cap for a fallen target).
  // A potential difference changes no optimal policy (exactly for gamma = 1)
  // but tells the learner which way the goal is long before the first
  // success. Units: reward per metre. 0 switches it off.
  double shaping_weight = 5.0;
  double shaping_cap = 0.5;          // m
  ExtraReading extra_reading = ExtraReading::kOwnGoal;  // how r_e's d1, d2 are read
};

// Where one object is after a step (table frame), as the simulator saw it.
struct ObjectState {
  Pose2 pose;          // centroid position (m) and yaw (rad)
  double z = 0;        // m, centre of mass height above the table surface
  double tilt = 0;     // rad, angle between body z and table z
  bool fell = false;   // fell off the table (simulator's rule)
};

// The task's view of one object. Fractions are of the footprint area.
struct ObjectStatus {
  bool target = false;                     // copied from the scene
  bool fell = false;                       // copied from the ObjectState
  double overhang_fraction = 0;            // area off the table rectangle / area
  std::array<double, 4> overhang_past{};   // fraction beyond each Edge's line
  bool com_inside = false;                 // COM >= com_margin inside table
  // Grasp point = centroid of the footprint part beyond an edge, within
  // workspace.usable_reach() of workspace.robot_base. When graspable, judged
  // for grasp_edge; otherwise for the graspable edge the object overhangs
  // most (false when it overhangs no graspable edge).
  bool reachable = false;
  bool graspable = false;                  // target meeting all conditions
  int grasp_edge = -1;                     // Edge index used, -1 if none
  // m, from the centroid to the goal set: the union over graspable edges of
  // the side of the table rectangle shrunk by com_margin (the segment at
  // com_margin inside that edge, between the shrunk rectangle's corners),
  // i.e. the farthest-out places the centroid may take. +infinity when the
  // table has no graspable edge. The "goal position" of the extra reward.
  double goal_distance = 0;
};

struct TaskStatus {
  std::vector<ObjectStatus> objects;
  bool any_fell = false;
  bool all_targets_graspable = false;
  bool success() const { return all_targets_graspable && !any_fell; }
};

// Judges every object. `states[i]` belongs to `scene.objects[i]` (shape and
// target flag are read from the scene; poses from `states`; scene poses are
// ignored). An object is graspable when it is a target, did not fall, and
// for some graspable edge e (table.graspable[e]): overhang_past[e] >=
// min_overhang_fraction, com_inside, and the grasp point beyond e is
// reachable; grasp_edge is the qualifying edge with the largest overhang
// (lowest index on ties). all_targets_graspable needs at least one target.
// Throws std::invalid_argument when the sizes of scene.objects and states
// differ. Pure function, thread-safe; about 1 us per object.
TaskStatus evaluate_task(const Scene& scene, const std::vector<ObjectState>& states,
                         const WorkspaceConfig& workspace, const TaskConfig& task);

// Why an episode ended.
enum class EpisodeEnd {
  kNone,        // goes on
  kSuccess,     // every target graspable at once, nothing fell
  kFell,        // an object fell off the table
  kStepLimit,   // TaskConfig::max_steps actions taken
  kUnstable,    // the physics produced bad numbers (never silently ignored)
};
std::string_view episode_end_name(EpisodeEnd end);

// m, from table-frame point p to the goal set of ObjectStatus::goal_distance.
double goal_distance(const TableSpec& table, double com_margin, Vec2 p);

}  // namespace flatslide
