# flatslide_robot_bridge: the real-robot bridge (issue 22). So far the
# motion side: robot.yaml, a slide as a tool path, the safety check, URScript.
add_library(flatslide_robot_bridge src/robot_config.cc src/tool_path.cc src/motion_safety.cc
  src/urscript.cc src/ur_state.cc src/motion_watchdog.cc src/ur_link.cc src/motion_executor.cc
  src/object_catalogue.cc src/tag_perception.cc src/perception.cc src/sim_world.cc src/image_masks.cc src/fake_ur.cc
  src/bridge_policy.cc src/bridge_io.cc src/sim_lab.cc src/bridge_episode.cc src/bridge_log.cc)
target_include_directories(flatslide_robot_bridge PUBLIC include)
# OpenCV's aruco (contrib) detects tag36h11 (DICT_APRILTAG_36h11); calib3d
# fits the homography.
target_link_libraries(flatslide_robot_bridge PUBLIC flatslide_sim flatslide_config flatslide_camera flatslide_masks flatslide_env flatslide_algo flatslide_expert opencv_core
  PRIVATE opencv_aruco opencv_calib3d opencv_imgproc flatslide_warnings)
