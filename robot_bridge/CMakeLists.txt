# flatslide_robot_bridge: the real-robot bridge. Perception (tags, the
# table homography, the catalogue's scene, image masks), the policy's
# decision through a simulated twin, the tool path and its safety check,
# URScript and the UR link with its watchdog, the episode loop and its log,
# the live weights, and the simulated lab (camera, fake controller, world).
add_library(flatslide_robot_bridge
  src/robot_config.cc src/tool_path.cc src/motion_safety.cc src/urscript.cc src/ur_state.cc
  src/motion_watchdog.cc src/ur_link.cc src/motion_executor.cc src/object_catalogue.cc
  src/tag_perception.cc src/perception.cc src/image_masks.cc src/camera_sources.cc src/sim_world.cc
  src/fake_ur.cc src/sim_lab.cc src/bridge_policy.cc src/bridge_io.cc src/bridge_episode.cc
  src/bridge_log.cc src/live_weights.cc src/sim_suites.cc)
target_include_directories(flatslide_robot_bridge PUBLIC include)
# OpenCV's aruco (contrib) detects tag36h11 (DICT_APRILTAG_36h11); calib3d
# fits the homography and undistorts; videoio reads V4L2 cameras.
target_link_libraries(flatslide_robot_bridge
  PUBLIC flatslide_sim flatslide_config flatslide_camera flatslide_masks flatslide_env flatslide_algo
         flatslide_expert flatslide_transport flatslide_weights opencv_core opencv_videoio
  PRIVATE opencv_aruco opencv_calib3d opencv_imgproc opencv_imgcodecs flatslide_warnings)

add_executable(robot_bridge src/main.cc)
target_link_libraries(robot_bridge PRIVATE flatslide_robot_bridge flatslide_cluster flatslide_trainer
  flatslide_process flatslide_cli flatslide_warnings)
