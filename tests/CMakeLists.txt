# One QtTest executable per area, each registered with CTest.
# bebal_add_test(tst_name SOURCES a.cpp … [LIBS extra…]) — links bebal::core and Qt6::Test,
# defines BEBAL_TEST_DATA (tests/data) and BEBAL_SOURCE_DIR for tests that read real files.
function(bebal_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE bebal::core Qt6::Test ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    BEBAL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BEBAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

# Every area unconditionally: a missing or renamed file is a configure error, never a test
# silently dropped.
foreach(area formats control sim experiment evolve cli reliability)
  add_subdirectory(${area})
endforeach()
# The studio's tests only when the studio is built (not in the headless preset).
if(BEBAL_BUILD_STUDIO)
  add_subdirectory(widgets)
endif()
