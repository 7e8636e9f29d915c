flatslide_test(nn_test
  SOURCES layers_test.cc gradcheck_test.cc optim_test.cc serialize_test.cc
  LIBS flatslide_nn)
