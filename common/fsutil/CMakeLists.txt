# flatslide_fsutil: crash-safe writes of checkpoint directories and files
# (temporary, fsync, rename). Depends on nothing of ours.
add_library(flatslide_fsutil src/atomic_dir.cc)
target_include_directories(flatslide_fsutil PUBLIC include)
target_link_libraries(flatslide_fsutil PRIVATE flatslide_warnings)
