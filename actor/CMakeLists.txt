# actor: runs episodes (MuJoCo scenes drawn by the curriculum) and publishes
# transitions and episode results. flatslide_actor is the plain-C++ core;
# the `actor` program (src/main.cc) wires it to DDS.
add_library(flatslide_actor src/actor.cc)
target_include_directories(flatslide_actor PUBLIC include)
target_link_libraries(flatslide_actor PUBLIC flatslide_algo flatslide_protocol flatslide_config
  flatslide_curriculum PRIVATE flatslide_weights flatslide_scenegen flatslide_warnings)

if(TARGET flatslide_transport)
  add_executable(actor src/main.cc)
  target_link_libraries(actor PRIVATE flatslide_cluster flatslide_warnings)
  flatslide_help_test(actor)
  flatslide_bad_flag_test(actor --id abc)
endif()
