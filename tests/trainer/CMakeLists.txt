flatslide_test(trainer_test SOURCES trainer_test.cc train_settings_test.cc
  baselines_trainer_test.cc LIBS flatslide_trainer)
flatslide_test(learning_test SOURCES learning_test.cc LIBS flatslide_trainer LABELS long)
