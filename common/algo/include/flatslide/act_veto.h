// The act-time vetoes of PerObjectTd3Config (veto_drag_m, veto_graspable)
// for the env's current state: what every acting program (actor, evaluator,
// tools, the robot bridge) passes to PerObjectTd3Agent::act. Reads object
// poses, shapes and the task status only, as perception gives them.
#pragma once

#include "flatslide/env.h"
#include "flatslide/per_object_td3_agent.h"

namespace flatslide {

// Empty when both vetoes are off. The function refers to env and agent:
// use it before either changes.
ActVeto make_act_veto(const SlideEnv& env, const PerObjectTd3Agent& agent);

}  // namespace flatslide
