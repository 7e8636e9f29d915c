# The distributed system's cores in one process (no DDS): actor, replay
# service, learner, evaluator, demonstration-state starts.
flatslide_test(cluster_test
  SOURCES demo_start_test.cc demonstrations_test.cc replay_service_test.cc actor_learner_test.cc
          evaluator_test.cc
  LIBS flatslide_actor flatslide_replay_service flatslide_learner flatslide_evaluator
       flatslide_weights flatslide_expert flatslide_scenegen flatslide_fsutil)

# Actors on one network namespace, replay and learner on another (label
# "netns": needs root and `ip netns`; skipped otherwise).
if(TARGET actor AND TARGET monitor)
  add_test(NAME cluster_multihost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(cluster_multihost PROPERTIES LABELS "netns" TIMEOUT 200
                       SKIP_RETURN_CODE 77)
endif()

# kill -9 of an actor, the learner and the replay, each restarted (label
# "faults", about a minute).
if(TARGET actor AND TARGET monitor)
  add_test(NAME cluster_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(cluster_faults PROPERTIES LABELS "faults" TIMEOUT 400)
endif()

if(TARGET flatslide_cluster)
  flatslide_test(cluster_config_test SOURCES cluster_config_test.cc lab_config_test.cc LIBS flatslide_cluster)
endif()

# A short end-to-end run with real processes on one host: published equals
# received, weights reach actors and a late evaluator, learner resume.
if(TARGET actor AND TARGET monitor)
  add_test(NAME cluster_e2e
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(cluster_e2e PROPERTIES LABELS "faults" TIMEOUT 300)
  # deploy/run_local.sh: its own copy of the settings survives an edit and a
  # restart (about 20 s).
  add_test(NAME cluster_run_local
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_local_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(cluster_run_local PROPERTIES LABELS "faults" TIMEOUT 300)
endif()
