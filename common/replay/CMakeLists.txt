# flatslide_replay: transitions in compact state form (plain data), the FIFO
# replay buffer with seeded sampling, the samples-per-insert rate limiter,
# the train/demo mixed sampler and binary snapshots. No simulator, no
# transport: the protocol and every DDS type build on it without MuJoCo.
add_library(flatslide_replay
  src/transition.cc
  src/validate.cc
  src/replay_rng.cc
  src/rate_limiter.cc
  src/replay_buffer.cc
  src/snapshot.cc
  src/mixed_sampler.cc)
target_include_directories(flatslide_replay PUBLIC include PRIVATE src)
target_link_libraries(flatslide_replay PUBLIC flatslide_task flatslide_sim_types flatslide_scene
  PRIVATE flatslide_warnings)
