add_library(flatslide_render src/render.cc src/draw.cc)
target_include_directories(flatslide_render PUBLIC include
  # sim_config.h (WorkspaceConfig) is header-only plain data.
  ${PROJECT_SOURCE_DIR}/common/sim/include)
target_link_libraries(flatslide_render
  PUBLIC flatslide_scene flatslide_geometry opencv_core
  PRIVATE flatslide_scenegen opencv_imgproc flatslide_warnings)
