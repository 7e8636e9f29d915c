# Interoperability with another DDS implementation: cyclone_probe, a Cyclone
# DDS (Debian's cyclonedds-dev) participant built from idl/flatslide.idl by
# Cyclone's idlc, reads and commands a running cluster (interop_test.sh).
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET flatslide_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/flatslide.idl)
add_executable(cyclone_probe cyclone_probe.c)
target_link_libraries(cyclone_probe PRIVATE flatslide_cyclone_types CycloneDDS::ddsc)
set_target_properties(cyclone_probe PROPERTIES C_STANDARD 11)
target_compile_options(cyclone_probe PRIVATE -Wall -Wextra -Werror)
# About 30 s: replay, learner and an actor, then the probe.
add_test(NAME interop_cyclone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interop_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(interop_cyclone PROPERTIES LABELS "interop" TIMEOUT 180)
