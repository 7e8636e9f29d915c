# libFuzzer harnesses for every reader of outside bytes (deploy/fuzz.sh
# builds them with clang, ASan and UBSan in build-fuzz/ and runs them).
# make_fuzz_seeds writes the binary seeds (and the YAML ones, from the
# repository's files) at build time; the text seeds of checkpoint_text are
# committed in fuzz/corpus/checkpoint_text/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FLATSLIDE_FUZZ needs clang (deploy/fuzz.sh configures it)")
endif()
add_custom_target(fuzz)
function(flatslide_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS} flatslide_warnings)
  add_dependencies(fuzz ${name}_fuzz)
endfunction()
flatslide_fuzzer(config LIBS flatslide_config flatslide_trainer flatslide_cluster flatslide_robot_bridge)
flatslide_fuzzer(weights_packet LIBS flatslide_weights flatslide_config)
flatslide_fuzzer(weights_file LIBS flatslide_weights)
flatslide_fuzzer(network_weights LIBS flatslide_nn)
flatslide_fuzzer(replay_snapshot LIBS flatslide_replay)
# The DDS messages: the IDL types and the conversion are internal to
# flatslide_transport (common/transport/src), as for tests/transport.
flatslide_fuzzer(idl_messages LIBS flatslide_transport flatslide_idl_dds)
target_include_directories(idl_messages_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/src)
flatslide_fuzzer(checkpoint_text LIBS flatslide_curriculum flatslide_learner flatslide_trainer)
add_executable(make_fuzz_seeds make_fuzz_seeds.cc)
target_link_libraries(make_fuzz_seeds PRIVATE flatslide_weights flatslide_config flatslide_nn
  flatslide_replay flatslide_transport flatslide_idl_dds flatslide_warnings)
target_include_directories(make_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/src)
target_compile_definitions(make_fuzz_seeds PRIVATE FLATSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fuzz make_fuzz_seeds)
