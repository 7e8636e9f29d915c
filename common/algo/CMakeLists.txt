# flatslide_algo: observations, the per-object networks, the algorithms
# (the paper's method and the four baselines behind agent.h).
add_library(flatslide_algo src/observation.cc src/set_net.cc src/per_object_td3_agent.cc src/behaviour_clone.cc
  src/critic_input.cc src/act_veto.cc src/act_lookahead.cc src/large_margin.cc
  src/batch_builder.cc src/agent_policy.cc src/agent.cc src/flat_state.cc src/pdqn_agent.cc
  src/qtd3_agent.cc src/arbitrary_td3_agent.cc)
target_include_directories(flatslide_algo PUBLIC include PRIVATE src)
target_link_libraries(flatslide_algo PUBLIC flatslide_nn flatslide_masks flatslide_sim
  flatslide_replay flatslide_recorder flatslide_expert
  PRIVATE flatslide_warnings)
