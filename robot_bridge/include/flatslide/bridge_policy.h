// The policy's action for a perceived scene. The scene is rebuilt in a
// simulated twin (SlideEnv::reset: built in MuJoCo and settled, as every
// training episode starts), so the observation, the set of slidable objects
// and the act-time vetoes come from the code the policy was trained with;
// the policy then acts greedily (no exploration).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/env.h"
#include "flatslide/object_catalogue.h"
#include "flatslide/policy.h"

namespace flatslide {

struct Decision {
  bool ok = false;
  SlideAction slide;    // object: an index into the perceived scene's objects
  std::string error;    // why there is no action
};

// What acts on the twin: a trained agent (greedy) or a scripted policy.
using Actor = std::function<AgentAction(const SlideEnv& twin, uint64_t seed)>;
Actor agent_actor(Agent& agent);
Actor policy_actor(Policy& policy);  // the scripted expert, for checking a lab without weights

// Refused (ok false, error says why): nothing slidable, a press action, an
// object index out of range or not slidable, a distance or angle that is
// not finite or a distance outside the primitive's bounds.
Decision decide(SlideEnv& twin, const Actor& act, const PerceivedScene& seen, uint64_t seed);

}  // namespace flatslide
