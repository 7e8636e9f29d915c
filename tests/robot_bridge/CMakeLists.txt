flatslide_test(robot_bridge_test SOURCES robot_config_test.cc urscript_test.cc ur_state_test.cc
  motion_executor_test.cc fake_ur.cc object_catalogue_test.cc tag_perception_test.cc
  perception_test.cc
  LIBS flatslide_robot_bridge flatslide_scenegen flatslide_masks opencv_aruco opencv_imgproc opencv_calib3d)
