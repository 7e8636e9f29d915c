# replay: the replay service (train buffer B_t, demo buffer B_d, rate
# limiter, snapshots). flatslide_replay_service is the plain-C++ core; the
# `replay` program (src/main.cc) wires it to DDS.
find_package(Threads REQUIRED)
add_library(flatslide_replay_service src/replay_service.cc src/demonstrations.cc
  src/demonstration_thread.cc)
target_include_directories(flatslide_replay_service PUBLIC include)
target_link_libraries(flatslide_replay_service PUBLIC flatslide_replay flatslide_protocol
  flatslide_config flatslide_curriculum
  Threads::Threads
  PRIVATE flatslide_recorder flatslide_expert flatslide_scenegen flatslide_fsutil
  flatslide_warnings)

if(TARGET flatslide_transport)
  add_executable(replay src/main.cc)
  target_link_libraries(replay PRIVATE flatslide_cluster flatslide_fsutil Threads::Threads flatslide_warnings)
  flatslide_help_test(replay)
endif()
