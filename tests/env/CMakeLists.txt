flatslide_test(env_test SOURCES env_test.cc LIBS flatslide_env)
