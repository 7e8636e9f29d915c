flatslide_test(config_test
  SOURCES yaml_fields_test.cc app_config_test.cc app_config_errors_test.cc scene_file_test.cc
  LIBS flatslide_config)
