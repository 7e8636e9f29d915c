#include "flatslide/bridge_policy.h"

#include <cmath>
#include <random>

namespace flatslide {

Actor agent_actor(Agent& agent) {
  return [&agent](const SlideEnv& twin, uint64_t seed) {
    std::mt19937_64 rng(seed);
    return agent.act(twin, Exploration{}, rng);
  };
}

Actor policy_actor(Policy& policy) {
  return [&policy](const SlideEnv& twin, uint64_t seed) {
    policy.begin_episode(twin, seed);
    AgentAction a;
    a.slide = policy.act(twin);
    return a;
  };
}

Decision decide(SlideEnv& twin, const Actor& act, const PerceivedScene& seen, uint64_t seed) {
  Decision d;
  twin.reset(seen.scene);
  const std::vector<bool> slidable = twin.slidable();
  bool any = false;
  for (bool s : slidable) any = any || s;
  if (!any) {
    d.error = "no object is slidable (each is off the table or beyond the reach)";
    return d;
  }
  const AgentAction a = act(twin, seed);
  if (a.press) {
    d.error = "the policy chose a press (ArbitraryTD3's primitive); the bridge drives slides only";
    return d;
  }
  const PrimitiveConfig& p = twin.config().sim.primitive;
  const SlideAction& s = a.slide;
  if (s.object < 0 || s.object >= static_cast<int>(slidable.size()) || !slidable[s.object]) {
    d.error = "the policy chose object " + std::to_string(s.object) + ", which is not slidable";
  } else if (!std::isfinite(s.distance) || !std::isfinite(s.angle)) {
    d.error = "the policy's distance or angle is not a finite number";
  } else if (s.distance < p.d_min - 1e-9 || s.distance > p.d_max + 1e-9) {
    d.error = "the policy's distance " + std::to_string(s.distance) + " m is outside [" +
              std::to_string(p.d_min) + ", " + std::to_string(p.d_max) + "]";
  } else {
    d.ok = true;
    d.slide = s;
  }
  return d;
}

}  // namespace flatslide
