# flatslide_recorder: transitions from a live SlideEnv (1-step and N-step
# episode recording, the env's state as a StateRecord): where the plain
# replay data (common/replay) meets the simulator.
add_library(flatslide_recorder src/recorder.cc src/env_state.cc)
target_include_directories(flatslide_recorder PUBLIC include)
target_link_libraries(flatslide_recorder PUBLIC flatslide_replay flatslide_env
  PRIVATE flatslide_warnings)
