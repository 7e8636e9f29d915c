flatslide_test(trainer_test SOURCES trainer_test.cc train_settings_test.cc
  baselines_trainer_test.cc LIBS flatslide_trainer)
# The learning test is in the CI suite (label "learning", about 7 minutes);
# its high COST makes ctest start it first so the rest runs beside it.
flatslide_test(learning_test SOURCES learning_test.cc LIBS flatslide_trainer LABELS learning
  PROPERTIES COST 100000)
