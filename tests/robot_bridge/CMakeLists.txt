flatslide_test(robot_bridge_test SOURCES robot_config_test.cc urscript_test.cc ur_state_test.cc
  motion_executor_test.cc object_catalogue_test.cc tag_perception_test.cc
  perception_test.cc sim_loop_test.cc camera_sources_test.cc live_weights_test.cc
  LIBS flatslide_robot_bridge flatslide_scenegen flatslide_masks flatslide_expert flatslide_config opencv_aruco opencv_imgproc opencv_calib3d opencv_imgcodecs)

# run_local.sh --bridge sim: the bridge on the live weights beside training.
add_test(NAME robot_bridge_live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_live_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(robot_bridge_live PROPERTIES LABELS "faults" TIMEOUT 300)
