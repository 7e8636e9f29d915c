# learner: updates the shared policy and Q weights from replay batches,
# publishes weights, owns the curriculum. flatslide_learner is the
# plain-C++ core; the `learner` program (src/main.cc) wires it to DDS.
add_library(flatslide_learner src/learner.cc src/learner_metrics.cc)
target_include_directories(flatslide_learner PUBLIC include PRIVATE src)
target_link_libraries(flatslide_learner PUBLIC flatslide_algo flatslide_protocol flatslide_config
  flatslide_curriculum PRIVATE flatslide_weights flatslide_fsutil flatslide_warnings)

if(TARGET flatslide_transport)
  add_executable(learner src/main.cc)
  target_link_libraries(learner PRIVATE flatslide_cluster flatslide_fsutil flatslide_warnings)
  flatslide_help_test(learner)
endif()
