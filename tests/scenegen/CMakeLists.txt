flatslide_test(scenegen_test
  SOURCES random_scene_test.cc challenging_scene_test.cc
  LIBS flatslide_scenegen)

# The checked-in evaluation suites (deploy/suites) read back and hold what
# their names promise. Needs the suite-file reader of common/config.
if(TARGET flatslide_config)
  flatslide_test(suite_files_test
    SOURCES suite_files_test.cc
    LIBS flatslide_scenegen flatslide_config)
endif()
