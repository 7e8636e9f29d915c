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
# the build tree; compiled into flatslide_idl_dds. With -typeobject, so that
# participants can publish XTypes type objects and other tools see our types
# (transport.type_information). Its constructors' calls to
# registerflatslideTypes() are cut out: they cost per construction (every
# ObjectRecord of a batch) and raced discovery once
# (../shared/notes/fast-dds-2.9.md); the transport registers once per
# process, before its first participant (participant.cc). fastcdr/Cdr.h
# goes before the type object header: after fastrtps/types/TypesBase.h,
# clang's C++20 reversed operator== makes Cdr.h's comparisons ambiguous.
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(SED sed REQUIRED)
set(flatslide_dds_gen ${CMAKE_CURRENT_BINARY_DIR}/gen_dds/flatslide/idl)
set(flatslide_dds_sources
  ${flatslide_dds_gen}/flatslide.cxx
  ${flatslide_dds_gen}/flatslide.h
  ${flatslide_dds_gen}/flatslidePubSubTypes.cxx
  ${flatslide_dds_gen}/flatslidePubSubTypes.h
  ${flatslide_dds_gen}/flatslideTypeObject.cxx
  ${flatslide_dds_gen}/flatslideTypeObject.h)
add_custom_command(
  OUTPUT ${flatslide_dds_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${flatslide_dds_gen}
  COMMAND ${FASTDDSGEN} -replace -typeobject -d ${flatslide_dds_gen} ${CMAKE_CURRENT_SOURCE_DIR}/flatslide.idl
  COMMAND ${SED} -i -e "/^ *registerflatslideTypes();$/d" ${flatslide_dds_gen}/flatslide.cxx
  COMMAND ${SED} -i -e "/^#include \"flatslideTypeObject.h\"$/i #include <fastcdr/Cdr.h>"
          ${flatslide_dds_gen}/flatslide.cxx ${flatslide_dds_gen}/flatslideTypeObject.cxx
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flatslide.idl
  COMMENT "fastddsgen -typeobject flatslide.idl"
  VERBATIM)
add_library(flatslide_idl_dds STATIC ${flatslide_dds_sources})
# Consumers include "flatslide/idl/flatslide.h" and ".../flatslidePubSubTypes.h".
target_include_directories(flatslide_idl_dds SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen_dds)
target_include_directories(flatslide_idl_dds SYSTEM PRIVATE ${flatslide_dds_gen})
target_link_libraries(flatslide_idl_dds PUBLIC fastrtps fastcdr)
set_target_properties(flatslide_idl_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
