# flatslide_protocol: the messages between the distributed processes as plain
# C++ types, their checksums and validate(). No transport (common/transport).
add_library(flatslide_protocol src/protocol.cc)
target_include_directories(flatslide_protocol PUBLIC include)
target_link_libraries(flatslide_protocol
  PUBLIC flatslide_replay flatslide_curriculum
  PRIVATE flatslide_warnings)
