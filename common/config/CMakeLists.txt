# flatslide_config: YAML reading layer, the app config, scene/suite files.
add_library(flatslide_config
  src/yaml_fields.cc
  src/map_reader.cc
  src/app_config_read.cc
  src/app_config_check.cc
  src/app_config_write.cc
  src/scene_file.cc)
target_include_directories(flatslide_config
  PUBLIC include
  PRIVATE src)
# The simulator's and the task's config structs are header-only plain data.
target_link_libraries(flatslide_config
  PUBLIC flatslide_scene flatslide_sim_types yaml-cpp
  PRIVATE flatslide_warnings)
target_compile_definitions(flatslide_config PRIVATE FLATSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
