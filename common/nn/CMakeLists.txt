# flatslide_nn: small float32 MLP/CNN library on Eigen, single-threaded.
# Binaries run where deploy/setup.sh built them, so the default targets the
# build machine's CPU (Eigen with AVX2/AVX-512 is about 3x faster than the
# SSE2 baseline: nn_bench). OFF gives portable x86-64 binaries.
option(FLATSLIDE_NATIVE "compile flatslide_nn and its users with -march=native" ON)

add_library(flatslide_nn
  src/linear.cc src/activations.cc src/layer_norm.cc src/conv2d.cc
  src/sequential.cc src/adam.cc src/param_ops.cc src/weights_proto.cc src/serialize.cc)
target_include_directories(flatslide_nn PUBLIC include)
target_link_libraries(flatslide_nn PUBLIC Eigen3::Eigen flatslide_idl_proto
  PRIVATE flatslide_fsutil flatslide_warnings)
# One thread, always: Eigen never spawns threads, even if OpenMP is enabled.
target_compile_definitions(flatslide_nn PUBLIC EIGEN_DONT_PARALLELIZE)
if(FLATSLIDE_NATIVE)
  # PUBLIC: every translation unit using Eigen types must agree on alignment.
  # GCC 12 reports false maybe-uninitialized warnings inside its own
  # AVX-512 intrinsic headers when Eigen uses them.
  target_compile_options(flatslide_nn PUBLIC -march=native -Wno-maybe-uninitialized)
endif()
