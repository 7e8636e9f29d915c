# flatslide_algo: observations, the per-object networks, the algorithms.
add_library(flatslide_algo src/observation.cc src/set_net.cc src/ours_agent.cc
  src/batch_builder.cc src/agent_policy.cc)
target_include_directories(flatslide_algo PUBLIC include)
target_link_libraries(flatslide_algo PUBLIC flatslide_nn flatslide_masks flatslide_sim
  flatslide_replay flatslide_expert
  PRIVATE flatslide_warnings)
