add_library(flatslide_masks src/raster.cc src/masks.cc src/egocentric.cc
  src/object_features.cc src/save_png.cc)
target_include_directories(flatslide_masks PUBLIC include)
target_include_directories(flatslide_masks SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(flatslide_masks
  PUBLIC flatslide_task opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs flatslide_warnings)
