# The project's message definitions, generated to C++ in the build tree.
# Generated code is compiled without flatslide_warnings (-Werror) and its
# include directory is SYSTEM, so its warnings never fail our build.
find_package(Protobuf 3.21 REQUIRED)

add_library(flatslide_idl_proto STATIC)
set(flatslide_idl_gen ${CMAKE_CURRENT_BINARY_DIR}/gen/flatslide/idl)
file(MAKE_DIRECTORY ${flatslide_idl_gen})
protobuf_generate(
  TARGET flatslide_idl_proto
  LANGUAGE cpp
  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/nn.proto
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${flatslide_idl_gen})
# Consumers include "flatslide/idl/nn.pb.h".
target_include_directories(flatslide_idl_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_include_directories(flatslide_idl_proto PRIVATE ${flatslide_idl_gen})
target_link_libraries(flatslide_idl_proto PUBLIC protobuf::libprotobuf)
set_target_properties(flatslide_idl_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# flatslide.idl (the DDS messages of common/protocol) through fastddsgen, into
# the build tree; compiled into flatslide_idl_dds. No -typeobject (see
# ../shared/notes/fast-dds-2.9.md: it costs per construction and raced
# discovery once).
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(flatslide_dds_gen ${CMAKE_CURRENT_BINARY_DIR}/gen_dds/flatslide/idl)
set(flatslide_dds_sources
  ${flatslide_dds_gen}/flatslide.cxx
  ${flatslide_dds_gen}/flatslide.h
  ${flatslide_dds_gen}/flatslidePubSubTypes.cxx
  ${flatslide_dds_gen}/flatslidePubSubTypes.h)
add_custom_command(
  OUTPUT ${flatslide_dds_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${flatslide_dds_gen}
  COMMAND ${FASTDDSGEN} -replace -d ${flatslide_dds_gen} ${CMAKE_CURRENT_SOURCE_DIR}/flatslide.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flatslide.idl
  COMMENT "fastddsgen flatslide.idl"
  VERBATIM)
add_library(flatslide_idl_dds STATIC ${flatslide_dds_sources})
# Consumers include "flatslide/idl/flatslide.h" and ".../flatslidePubSubTypes.h".
target_include_directories(flatslide_idl_dds SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen_dds)
target_include_directories(flatslide_idl_dds SYSTEM PRIVATE ${flatslide_dds_gen})
target_link_libraries(flatslide_idl_dds PUBLIC fastrtps fastcdr)
set_target_properties(flatslide_idl_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
