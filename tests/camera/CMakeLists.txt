flatslide_test(camera_test SOURCES camera_model_test.cc sim_camera_test.cc
  LIBS flatslide_camera opencv_aruco opencv_imgproc)
