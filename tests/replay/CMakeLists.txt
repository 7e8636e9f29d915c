flatslide_test(replay_test
  SOURCES
    transition_test.cc
    n_step_test.cc
    replay_buffer_test.cc
    sampling_test.cc
    rate_limiter_test.cc
    snapshot_test.cc
    recorder_env_test.cc
  LIBS flatslide_replay flatslide_recorder flatslide_masks)
