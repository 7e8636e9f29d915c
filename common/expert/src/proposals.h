// Internal: the expert's candidate primitives (step 4 of expert.h).
#pragma once

#include <vector>

#include "planar.h"

namespace flatslide::expert_internal {

struct Proposal {
  SlideAction action;     // object, distance (m), angle (rad, table frame)
  double prior = 0;       // estimated actions, this one included
  // Final slides only: the target's centroid is aimed `goal_inside` metres
  // inside edge line n·p = c (for the look-ahead's correction).
  Vec2 edge_n;
  double edge_c = 0;
  double goal_inside = -1;  // negative: not a final slide
  const char* kind = "";  // "direct", "final", "angled", "detour", "diagonal", "clear", "fallback"
};

// What the proposals need to know besides the layout.
struct ProposalContext {
  const ExpertConfig* cfg = nullptr;
  const TaskConfig* task = nullptr;
  const PrimitiveConfig* bounds = nullptr;
  std::vector<bool> graspable;  // per object, the task's judgement now
  std::vector<bool> slidable;   // per object, SlideEnv::slidable()
};

// Proposals a-d of expert.h, merged and sorted by prior (stable).
std::vector<Proposal> make_proposals(const Layout& layout, const ProposalContext& ctx);

// Step 6 of expert.h: every slidable object toward the table centre.
std::vector<Proposal> fallback_proposals(const Layout& layout, const ProposalContext& ctx);

}  // namespace flatslide::expert_internal
