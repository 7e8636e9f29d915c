flatslide_test(algo_test SOURCES set_net_test.cc per_object_td3_agent_test.cc baselines_test.cc behaviour_clone_test.cc
  critic_input_test.cc act_veto_test.cc act_lookahead_test.cc act_lookahead_refine_test.cc act_lookahead_cut_test.cc large_margin_test.cc
  LIBS flatslide_algo flatslide_config flatslide_scenegen)
