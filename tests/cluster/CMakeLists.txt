# The distributed system's cores in one process (no DDS): actor, replay
# service, learner, evaluator, demonstration-state starts.
flatslide_test(cluster_test
  SOURCES demo_start_test.cc replay_service_test.cc actor_learner_test.cc evaluator_test.cc
  LIBS flatslide_actor flatslide_replay_service flatslide_learner flatslide_evaluator
       flatslide_weights flatslide_expert flatslide_scenegen)
