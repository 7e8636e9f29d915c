flatslide_test(geometry_test
  SOURCES
    moments_test.cc
    clip_test.cc
    inset_test.cc
    overlap_test.cc
    hull_test.cc
    pose_test.cc
  LIBS flatslide_geometry)
