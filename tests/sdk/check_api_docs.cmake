# cmake -DDOXYGEN=… -DDOXYFILE=… -DLOG=… -P check_api_docs.cmake
# Runs Doxygen over the public headers (the `docs` target's Doxyfile) and fails on any warning
# (an undocumented class, function or member, a broken command).
file(REMOVE ${LOG})
get_filename_component(log_dir ${LOG} DIRECTORY)
file(MAKE_DIRECTORY ${log_dir})
execute_process(COMMAND ${DOXYGEN} ${DOXYFILE} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen failed:\n${err}")
endif()
file(STRINGS ${LOG} warnings)
list(FILTER warnings EXCLUDE REGEX "^$")
if(warnings)
  list(JOIN warnings "\n" warnings)
  message(FATAL_ERROR "the public headers' API reference has warnings:\n${warnings}")
endif()
message(STATUS "API reference: no warnings")
