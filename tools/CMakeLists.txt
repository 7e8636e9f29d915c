# Command-line tools. Each prints its usage with --help.

# make_suites: generates the evaluation suites deploy/suites/*.yaml.
add_executable(make_suites make_suites.cc)
target_link_libraries(make_suites PRIVATE flatslide_scenegen flatslide_config flatslide_warnings)

# render_scene: a scene file or one scene of a suite file to PNG.
add_executable(render_scene render_scene.cc)
target_link_libraries(render_scene
  PRIVATE flatslide_render flatslide_scenegen flatslide_config opencv_imgcodecs flatslide_warnings)

flatslide_help_test(make_suites)
flatslide_help_test(render_scene)
