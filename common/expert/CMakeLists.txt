# flatslide_expert: the Policy interface, the scripted expert (geometric
# proposals + simulated one-step look-ahead) and the uniform random policy.
add_library(flatslide_expert
  src/random_policy.cc
  src/rollout.cc
  src/planar.cc
  src/proposals.cc
  src/expert.cc
  src/demo_start.cc
  src/step_tally.cc)
target_include_directories(flatslide_expert PUBLIC include PRIVATE src)
target_link_libraries(flatslide_expert
  PUBLIC flatslide_env
  PRIVATE flatslide_warnings)
