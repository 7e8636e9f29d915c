// The choice of the paper's agent for the env's current state, as every
// acting program makes it (actors, evaluator, tools, the robot bridge):
// observation, the act-time vetoes (act_veto.h), PerObjectTd3Agent::act, and
// with PerObjectTd3Config::lookahead > 0 the simulated look-ahead described
// there. The look-ahead serves greedy acting only (evaluation, the bridge,
// the actors' greedy episodes when cluster.yaml's actor.lookahead is on): an
// exploring act (epsilon or delta above 0) is the agent's own, so training
// data keeps its exploration. It draws no random numbers.
#pragma once

#include <random>
#include <vector>

#include "flatslide/env.h"
#include "flatslide/observation.h"
#include "flatslide/per_object_td3_agent.h"

namespace flatslide {

// What one choice's look-ahead simulated (the bench, tests).
struct LookaheadTally {
  int slides = 0;  // twin slides: the candidates' and their rollouts' steps
  int cut = 0;     // rollouts stopped by PerObjectTd3Config::lookahead_cut
};

// `columns` is scratch space for the observation (reused across calls);
// `tally`, where given, gains what the look-ahead simulated.
ActionChoice choose_action(PerObjectTd3Agent& agent, ObservationBuilder& observations,
                           const SlideEnv& env, const Exploration& explore,
                           std::mt19937_64& rng, std::vector<float>& columns,
                           LookaheadTally* tally = nullptr);

}  // namespace flatslide
