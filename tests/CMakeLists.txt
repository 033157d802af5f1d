# One QtTest executable per area, each registered with CTest.
# bebal_add_test(tst_name SOURCES a.cpp … [LIBS extra…]) — links bebal::core and Qt6::Test,
# defines BEBAL_TEST_DATA (tests/data) and BEBAL_SOURCE_DIR for tests that read real files.
#
# Targets for the sanitizer builds (tools/test-sanitizers.sh): `bebal_tests` builds every test
# executable and what the tests run (bebal, bebal-studio, evolve_child), nothing else (no
# benchmarks); `bebal_threaded_tests` only the tests that start threads, which also carry the
# CTest label `threads` (run them with `ctest -L threads`).
set(BEBAL_THREADED_TESTS
  tst_evaluatorpool tst_evolution tst_resume # EvaluatorPool's std::threads, Evolution::run
  tst_livesession                            # LiveSession on a QThread, queued calls both ways
  tst_livedebug                              # its trace, seeks and breakpoints across the thread
  tst_cli                                    # `bebal evolve --threads 2`, resume, replay
  tst_blendcli                               # the same for blended and structure-evolving experiments
  tst_sweep)                                 # `bebal sweep --jobs 2`: runs on threads, killed and resumed
if(BEBAL_BUILD_STUDIO)
  # The studio's hosts: EvolutionHost (evolution thread + evaluation workers posting to the GUI),
  # SimulationHost (the simulation thread) under the experiment panel; LiveProgramUpdater.
  # The timeline view fed by a session on its thread.
  list(APPEND BEBAL_THREADED_TESTS tst_experimentpanel tst_liveedit tst_timeline)
endif()
add_custom_target(bebal_tests)
add_custom_target(bebal_threaded_tests)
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
  add_dependencies(bebal_tests ${name})
  if(name IN_LIST BEBAL_THREADED_TESTS)
    set_tests_properties(${name} PROPERTIES LABELS threads)
    add_dependencies(bebal_threaded_tests ${name})
  endif()
endfunction()

# Every area unconditionally: a missing or renamed file is a configure error, never a test
# silently dropped.
foreach(area formats control sim experiment evolve plugin cli reliability sdk)
  add_subdirectory(${area})
endforeach()
# The studio's tests only when the studio is built (not in the headless preset).
if(BEBAL_BUILD_STUDIO)
  add_subdirectory(widgets)
endif()
# The MPI tests only in the MPI build (cmake --preset mpi): they need mpirun.
if(BEBAL_WITH_MPI)
  add_subdirectory(mpi)
endif()
foreach(t ${BEBAL_THREADED_TESTS})
  if(NOT TARGET ${t})
    message(FATAL_ERROR "BEBAL_THREADED_TESTS names ${t}, which no bebal_add_test() registers")
  endif()
endforeach()
