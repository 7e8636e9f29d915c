# flatslide_replay: transitions in compact state form, episode recording
# (1-step and N-step), the FIFO replay buffer with seeded sampling, the
# samples-per-insert rate limiter, the train/demo mixed sampler and binary
# snapshots. Plain C++ types; no transport.
add_library(flatslide_replay
  src/transition.cc
  src/validate.cc
  src/recorder.cc
  src/replay_rng.cc
  src/rate_limiter.cc
  src/replay_buffer.cc
  src/snapshot.cc
  src/mixed_sampler.cc)
target_include_directories(flatslide_replay PUBLIC include PRIVATE src)
target_link_libraries(flatslide_replay PUBLIC flatslide_env PRIVATE flatslide_warnings)
