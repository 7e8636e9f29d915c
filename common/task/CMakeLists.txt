add_library(flatslide_task src/task.cc src/reward.cc)
target_include_directories(flatslide_task PUBLIC include)
# sim_config.h is header-only plain data; no need to link the simulator.
target_link_libraries(flatslide_task PUBLIC flatslide_scene flatslide_sim_types
  PRIVATE flatslide_warnings)
