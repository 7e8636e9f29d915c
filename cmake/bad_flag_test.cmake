# Run by flatslide_bad_flag_test: PROGRAM FLAG VALUE must exit with status 2
# (a bad command line) and say on stderr "NAME: FLAG: 'VALUE' ...".
execute_process(COMMAND "${PROGRAM}" "${FLAG}" "${VALUE}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${err}")
if(NOT status EQUAL 2)
  message(FATAL_ERROR "exit status ${status}, not 2")
endif()
string(FIND "${err}" "${NAME}: ${FLAG}: '${VALUE}'" at)
if(at EQUAL -1)
  message(FATAL_ERROR "stderr does not name ${FLAG} and '${VALUE}'")
endif()
