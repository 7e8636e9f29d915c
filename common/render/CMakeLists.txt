add_library(flatslide_render src/render.cc src/draw.cc)
target_include_directories(flatslide_render PUBLIC include)
# sim_config.h (WorkspaceConfig) is header-only plain data.
target_link_libraries(flatslide_render
  PUBLIC flatslide_scene flatslide_geometry flatslide_sim_types opencv_core
  PRIVATE flatslide_scenegen opencv_imgproc flatslide_warnings)
