# flatslide_transport: the protocol's messages over Fast DDS 2.9 (Node,
# Writer<T>, Reader<T>); QoS in deploy/dds/profiles.xml. Fast DDS and the
# generated IDL types stay in src/.
add_library(flatslide_transport
  src/config.cc
  src/participant.cc
  src/endpoint.cc
  src/endpoints.cc
  src/node.cc
  src/convert.cc
  src/convert_state.cc
  src/idl_limits.cc)
target_include_directories(flatslide_transport PUBLIC include PRIVATE src)
target_link_libraries(flatslide_transport
  PUBLIC flatslide_protocol flatslide_config
  PRIVATE flatslide_idl_dds flatslide_warnings)
