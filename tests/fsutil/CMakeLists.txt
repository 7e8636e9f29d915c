flatslide_test(fsutil_test SOURCES atomic_dir_test.cc LIBS flatslide_fsutil)
