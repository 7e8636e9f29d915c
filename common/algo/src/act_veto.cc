#include "flatslide/act_veto.h"

#include "flatslide/slide_plan.h"

namespace flatslide {

ActVeto make_act_veto(const SlideEnv& env, const PerObjectTd3Agent& agent) {
  const PerObjectTd3Config& c = agent.config();
  if (c.veto_drag_m <= 0 && !c.veto_graspable) return {};
  return [&env, &agent](int k, float a_d, float a_theta) {
    const PerObjectTd3Config& c = agent.config();
    const ObjectStatus& status = env.status().objects.at(k);
    if (c.veto_graspable && status.target && status.graspable) return true;
    if (c.veto_drag_m <= 0) return false;
    ActionChoice choice;
    choice.object = k;
    choice.a_d = a_d;
    choice.a_theta = a_theta;
    const SlideAction s = agent.to_slide(choice);
    const Pose2& p = env.states().at(k).pose;
    const SlidePlan plan = plan_drag(env.scene(), env.states(), env.config().sim.workspace,
                                     env.config().sim.primitive, k, {p.x, p.y}, s.distance,
                                     s.angle);
    return plan.ok && plan.distance < c.veto_drag_m;
  };
}

}  // namespace flatslide
