add_library(flatslide_scenegen src/rng.cc src/placement.cc src/random_scene.cc src/challenging.cc)
target_include_directories(flatslide_scenegen PUBLIC include)
# sim_config.h (WorkspaceConfig) is header-only plain data; no need to link the simulator.
target_link_libraries(flatslide_scenegen PUBLIC flatslide_scene flatslide_geometry flatslide_sim_types
  PRIVATE flatslide_warnings)
