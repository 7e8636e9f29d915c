# flatslide_cli: the command-line parser of every program (typed flags,
# checked values, generated --help) and their shared main().
add_library(flatslide_cli src/parser.cc src/values.cc)
target_include_directories(flatslide_cli PUBLIC include)
target_link_libraries(flatslide_cli PRIVATE flatslide_warnings)
