# The weights file (acting networks alone, models/): round trip through an
# agent and the errors of a damaged file.
flatslide_test(weights_test SOURCES weights_file_test.cc LIBS flatslide_weights flatslide_config)
