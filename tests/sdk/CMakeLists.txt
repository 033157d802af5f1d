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
# documented (only where Doxygen is installed).
if(BEBAL_DOXYFILE)
  add_test(NAME sdk_api_documented
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${BEBAL_DOXYFILE}
                   -DLOG=${PROJECT_BINARY_DIR}/docs/warnings.log
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_api_docs.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(sdk_api_documented PROPERTIES LABELS sdk TIMEOUT 300)
endif()

# sdk_install: `cmake --install` into a temporary prefix; checks the tree (lib with SONAME,
# headers, CMake package, .pc, resources, RUNPATH) and runs the installed `bebal validate` on an
# installed example from another working directory.
set(BEBAL_TEST_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/install-prefix)
add_test(NAME sdk_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${BEBAL_TEST_PREFIX} -DVERSION=${PROJECT_VERSION}
                 "-DHEADERS=${bebal_public_joined}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(sdk_install PROPERTIES LABELS "install;sdk" TIMEOUT 120 FIXTURES_SETUP bebal_installed
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)
# sdk_consumer: a program built against the installed tree with find_package(Bebal 0.2) and with
# pkg-config loads an installed example and runs a trial. Not in the sanitizer or fuzz builds
# (a consumer would have to be built with their flags too).
if(NOT BEBAL_SANITIZE AND NOT BEBAL_SANITIZE_THREAD AND NOT BEBAL_FUZZ)
  add_test(NAME sdk_consumer
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${BEBAL_TEST_PREFIX} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
  set_tests_properties(sdk_consumer PROPERTIES LABELS "install;sdk" TIMEOUT 300 FIXTURES_REQUIRED bebal_installed)
  # sdk_plugin_example: the installed plugin example, copied to a folder of its own, built there
  # against the installed SDK, then validated (--list), evolved by the installed bebal and by the
  # installed studio through its .exp's PLUGINS line (check_plugin_example.cmake).
  add_test(NAME sdk_plugin_example
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${BEBAL_TEST_PREFIX} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plugin-example
                   "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plugin_example.cmake)
  set_tests_properties(sdk_plugin_example PROPERTIES LABELS "install;sdk" TIMEOUT 300 FIXTURES_REQUIRED bebal_installed)
endif()
