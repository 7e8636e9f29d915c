flatslide_test(render_test
  SOURCES render_test.cc
  LIBS flatslide_render flatslide_scenegen)
