# flatslide_curriculum: Algorithm 1's curriculum controller (pure logic).
add_library(flatslide_curriculum src/curriculum.cc)
target_include_directories(flatslide_curriculum PUBLIC include)
target_link_libraries(flatslide_curriculum PRIVATE flatslide_geometry flatslide_warnings)
