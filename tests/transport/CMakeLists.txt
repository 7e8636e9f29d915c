# Transport tests: round trips through DDS in one process, rejection of raw
# invalid samples, config errors; the conversion alone, without DDS
# (transport_convert_test); the netns test runs two processes on two
# network namespaces (label "netns", needs root and `ip netns`).
flatslide_test(transport_test
  SOURCES roundtrip_test.cc reject_test.cc config_test.cc type_object_test.cc test_util.cc
  LIBS flatslide_transport flatslide_idl_dds)
# The reject tests write raw IDL samples through the internal endpoints.
target_include_directories(transport_test PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/src)

# Conversion only, no DDS participant: safe to run beside other runs.
flatslide_test(transport_convert_test
  SOURCES convert_test.cc
  LIBS flatslide_transport flatslide_idl_dds)
target_include_directories(transport_convert_test PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/src)

add_executable(transport_probe transport_probe.cc test_util.cc)
target_link_libraries(transport_probe PRIVATE flatslide_cli flatslide_transport flatslide_warnings)
target_compile_definitions(transport_probe PRIVATE FLATSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flatslide_help_test(transport_probe)
# DDS-Security at each level with real processes and intruders (about a
# minute; needs openssl, which setup.sh installs).
add_test(NAME transport_security
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(transport_security PROPERTIES LABELS "security" TIMEOUT 180)
add_test(NAME transport_netns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh $<TARGET_FILE:transport_probe>)
set_tests_properties(transport_netns PROPERTIES LABELS "netns" TIMEOUT 60 SKIP_RETURN_CODE 77)
