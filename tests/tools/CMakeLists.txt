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
# deploy/reproduce.sh's plan, generated configs (read by check_config),
# curves, tables and figure, without training; Debian's python3, whose
# python3-yaml and python3-matplotlib setup.sh installs.
if(TARGET check_config)
  find_program(FLATSLIDE_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT FLATSLIDE_DEBIAN_PYTHON)
    find_program(FLATSLIDE_DEBIAN_PYTHON python3 REQUIRED)
  endif()
  add_test(NAME reproduce_test
           COMMAND ${FLATSLIDE_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/deploy/reproduce/test_reproduce.py
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(reproduce_test PROPERTIES LABELS "unit" TIMEOUT 120)
endif()
if(TARGET check_config AND TARGET evaluate)
  add_test(NAME reproduce_smoke_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_smoke_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(reproduce_smoke_test PROPERTIES LABELS "long" TIMEOUT 600)
endif()
# deploy/soak_report.py's figures from a hand-made soak run directory.
if(FLATSLIDE_DEBIAN_PYTHON)
  add_test(NAME soak_report_test
           COMMAND ${FLATSLIDE_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/deploy/test_soak_report.py)
  set_tests_properties(soak_report_test PROPERTIES LABELS "unit" TIMEOUT 60)
endif()
