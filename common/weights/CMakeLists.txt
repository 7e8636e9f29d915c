# flatslide_weights: the weights topic's payload packed from / into an
# PerObjectTd3Agent (policy and first critic). Plain C++; no transport.
add_library(flatslide_weights src/weights_codec.cc src/weights_file.cc)
target_include_directories(flatslide_weights PUBLIC include)
target_link_libraries(flatslide_weights PUBLIC flatslide_algo flatslide_protocol
  PRIVATE flatslide_warnings)
