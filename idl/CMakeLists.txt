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
