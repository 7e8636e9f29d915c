flatslide_test(trainer_test SOURCES trainer_test.cc LIBS flatslide_trainer)
