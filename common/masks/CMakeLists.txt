add_library(flatslide_masks src/raster.cc src/masks.cc src/egocentric.cc
  src/object_features.cc src/save_png.cc)
target_include_directories(flatslide_masks PUBLIC include)
target_include_directories(flatslide_masks SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(flatslide_masks
  PUBLIC flatslide_task opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs flatslide_warnings)

add_executable(masks_bench bench/masks_bench.cc)
target_link_libraries(masks_bench PRIVATE flatslide_cli flatslide_masks opencv_imgproc flatslide_warnings)

flatslide_help_test(masks_bench)
