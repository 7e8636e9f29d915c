# evaluator: scores the live policy on fixed scene suites. flatslide_evaluator
# is the plain-C++ core; the `evaluator` program (src/main.cc) wires it to DDS.
add_library(flatslide_evaluator src/evaluator.cc)
target_include_directories(flatslide_evaluator PUBLIC include)
target_link_libraries(flatslide_evaluator PUBLIC flatslide_algo flatslide_protocol flatslide_config
  PRIVATE flatslide_weights flatslide_warnings)

if(TARGET flatslide_transport)
  add_executable(evaluator src/main.cc)
  target_link_libraries(evaluator PRIVATE flatslide_cluster flatslide_warnings)
  flatslide_help_test(evaluator)
  flatslide_bad_flag_test(evaluator --domain 233)
endif()
