flatslide_test(sim_test SOURCES primitive_test.cc state_test.cc table_guard_test.cc slide_plan_test.cc
  contact_model_test.cc LIBS flatslide_sim)
