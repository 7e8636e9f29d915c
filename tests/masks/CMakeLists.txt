flatslide_test(masks_test
  SOURCES global_masks_test.cc egocentric_masks_test.cc coverage_masks_test.cc object_features_test.cc
          save_png_test.cc
  LIBS flatslide_masks)
