# The include check: docs/layers.md's table against every #include of the
# source tree (no library linked: it reads files).
flatslide_test(layers_test SOURCES layers_test.cc layer_check.cc LIBS)
