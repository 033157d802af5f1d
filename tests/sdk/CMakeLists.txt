# The SDK's seams (issue 10). BEBAL_PUBLIC_HEADERS (core/CMakeLists.txt) is the header set.
#
# sdk_public_headers: the public headers, copied alone, compile with only Qt's include
# directories and pull in no Box2D, OpenCV, muparser or MPI header.
list(TRANSFORM BEBAL_PUBLIC_HEADERS REPLACE "^${PROJECT_SOURCE_DIR}/" "" OUTPUT_VARIABLE bebal_public_relative)
list(JOIN bebal_public_relative "|" bebal_public_joined)
add_test(NAME sdk_public_headers
         COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DHEADERS=${bebal_public_joined}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/public-headers
                 "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:Qt6::Core,INTERFACE_INCLUDE_DIRECTORIES>,|>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_public_headers.cmake)
set_tests_properties(sdk_public_headers PROPERTIES LABELS sdk TIMEOUT 120)

# sdk_api_documented: Doxygen finds every class, function and member of the public headers
# documented (only where Doxygen is installed). BEBAL_DOCS_PENDING: headers that another change
# of issue 10 rewrites (core/formats' files); their remaining warnings are listed, not failed.
if(BEBAL_DOXYFILE)
  set(BEBAL_DOCS_PENDING core/formats/experimentfile.h core/formats/playerconfig.h core/formats/varfile.h core/formats/worldfile.h)
  list(JOIN BEBAL_DOCS_PENDING "|" bebal_pending_joined)
  add_test(NAME sdk_api_documented
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${BEBAL_DOXYFILE}
                   -DLOG=${PROJECT_BINARY_DIR}/docs/warnings.log "-DPENDING=${bebal_pending_joined}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_api_docs.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(sdk_api_documented PROPERTIES LABELS sdk TIMEOUT 300)
endif()
