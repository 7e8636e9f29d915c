# flatslide_camera: the camera model (intrinsics, distortion, pose) and the
# simulated top camera (MuJoCo offscreen rendering through surfaceless EGL).
add_library(flatslide_camera src/camera_model.cc src/camera_xml.cc src/egl_context.cc src/sim_camera.cc)
target_include_directories(flatslide_camera PUBLIC include)
# MuJoCo's GL loader takes eglGetProcAddress once libEGL is loaded; no
# OSMesa may be linked beside it (../shared/notes/rendering-and-perception.md).
target_link_libraries(flatslide_camera PUBLIC flatslide_scene flatslide_geometry flatslide_sim_types opencv_core
  PRIVATE mujoco::mujoco EGL opencv_calib3d opencv_imgproc opencv_imgcodecs opencv_aruco flatslide_warnings)
