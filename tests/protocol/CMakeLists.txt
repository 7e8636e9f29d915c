flatslide_test(protocol_test
  SOURCES
    transfer_validate_test.cc
    control_validate_test.cc
    transition_validate_test.cc
  LIBS flatslide_protocol)
