# Tools driven as a user runs them (about 10 s).
if(TARGET offline_train AND TARGET record_demos AND TARGET evaluate)
  add_test(NAME offline_train_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/offline_train_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(offline_train_test PROPERTIES LABELS "unit" TIMEOUT 120)
endif()
if(TARGET offline_train AND TARGET record_demos AND TARGET evaluate)
  add_test(NAME offline_sweep_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/offline_sweep_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(offline_sweep_test PROPERTIES LABELS "unit" TIMEOUT 120)
endif()
