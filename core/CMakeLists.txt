# The core: one static library per floor, each linking only the floors below it
# (formats <- control <- sim <- experiment <- evolve, plugin). bebal::core is all of them.
add_subdirectory(formats)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(experiment)
add_subdirectory(evolve)
add_subdirectory(plugin)

# bebal::core is one shared library, libbebal.so (SONAME libbebal.so.MAJOR.MINOR: within 0.x a
# minor version may change the ABI), made of every floor whole. Everything in the tree links it,
# never a floor next to it (that would be two copies of the floor); only self-contained programs
# (benchmarks that wrap symbols, evolve_child) link floors alone. Box2D, OpenCV and muparser are
# the library's private dependencies; its users need Qt 6 Core.
set(BEBAL_FLOORS bebal_formats bebal_control bebal_sim bebal_experiment bebal_evolve bebal_plugin)
add_library(bebal_core SHARED libraryversion.h libraryversion.cpp)
add_library(bebal::core ALIAS bebal_core)
add_library(Bebal::core ALIAS bebal_core)
set(bebal_whole)
foreach(floor IN LISTS BEBAL_FLOORS)
  list(APPEND bebal_whole $<TARGET_FILE:${floor}>)
endforeach()
target_link_libraries(bebal_core
  PRIVATE -Wl,--whole-archive ${bebal_whole} -Wl,--no-whole-archive ${BEBAL_FLOORS}
  PUBLIC $<BUILD_INTERFACE:bebal::settings> Qt6::Core Threads::Threads)
# Every symbol resolved at link time (not in the sanitizer and fuzz builds: their runtimes may
# live in the executable).
if(NOT BEBAL_SANITIZE AND NOT BEBAL_SANITIZE_THREAD AND NOT BEBAL_FUZZ)
  target_link_options(bebal_core PRIVATE -Wl,--no-undefined)
endif()
target_compile_features(bebal_core PUBLIC cxx_std_23)
target_include_directories(bebal_core INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bebal>)
set_target_properties(bebal_core PROPERTIES
  OUTPUT_NAME bebal EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# The library calls its own functions directly, as when it was static (-fPIC alone would let
# another library interpose them, which keeps the compiler from inlining them).
foreach(t IN LISTS BEBAL_FLOORS ITEMS bebal_core)
  target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
endforeach()

# The SDK's public headers (docs/extending.md): what a plugin or an out-of-tree program includes,
# installed as include/bebal/core/… (the package's include directory is include/bebal, so the
# same `#include "core/control/registry.h"` works in the tree and outside it). The entry points
# (registry, sensor and behaviour interfaces, RobotIO, trial metrics and world read access,
# experiment loading and running) and every core header they include; none names a Box2D,
# OpenCV or muparser type (tests/sdk compiles them alone, from a copy of just this set).
set(BEBAL_PUBLIC_HEADERS
  libraryversion.h
  # control: the registry, the controller's view of a robot, custom behaviours, validation
  control/registry.h control/robotio.h control/custombehaviour.h control/builtins.h
  control/program.h control/random.h control/validator.h control/prioritycontroller.h control/worldreader.h
  control/controllerstructure.h
  # formats: the files and their diagnostics
  formats/diagnostic.h formats/behaviourdocument.h formats/varfile.h formats/experimentfile.h
  formats/worldfile.h formats/stagetokenizer.h formats/playerconfig.h
  # sim: the scene a world is built from, the world and its robots (read access)
  sim/geometry.h sim/scene.h sim/scenebuilder.h sim/bodygrid.h sim/raycaster.h sim/world.h sim/simrobot.h
  # experiment: loading an experiment, running trials, their metrics and fitness
  experiment/setup.h experiment/trial.h experiment/experimentloader.h experiment/fitnessexpression.h
  experiment/trialfunctionvalues.h
  # plugin: the plugin API (a plugin includes plugin.h) and the loader
  plugin/plugin.h plugin/pluginloader.h
  # evolve: the genetic algorithm and its run files
  evolve/evaluator.h evolve/trialevaluator.h evolve/evolution.h evolve/generationstats.h
  evolve/geneticoperators.h evolve/runlog.h
)
list(TRANSFORM BEBAL_PUBLIC_HEADERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(BEBAL_PUBLIC_HEADERS ${BEBAL_PUBLIC_HEADERS} PARENT_SCOPE)

# `cmake --build build --target docs`: the API reference of the public headers (build/docs/html),
# when Doxygen is installed (Debian: doxygen). Undocumented classes and functions are warnings.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "Bebal SDK")
  set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
  set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR})
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR})
  set(DOXYGEN_FULL_PATH_NAMES YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_EXTRACT_ALL NO)
  set(DOXYGEN_EXTRACT_PRIVATE NO)
  set(DOXYGEN_HIDE_UNDOC_MEMBERS NO)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED YES)
  set(DOXYGEN_WARN_NO_PARAMDOC NO)
  set(DOXYGEN_WARN_LOGFILE ${PROJECT_BINARY_DIR}/docs/warnings.log)
  set(DOXYGEN_JAVADOC_AUTOBRIEF YES)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_ENABLE_PREPROCESSING YES)
  set(DOXYGEN_MACRO_EXPANSION YES)
  set(DOXYGEN_PREDEFINED "Q_DECLARE_FLAGS(a,b)=" "Q_DECLARE_OPERATORS_FOR_FLAGS(a)=")
  # Operators (memberwise ==, Vec2's arithmetic) say what they do by their names.
  set(DOXYGEN_EXCLUDE_SYMBOLS "bebal::World::Physics" "operator*")
  doxygen_add_docs(docs ${BEBAL_PUBLIC_HEADERS} ${PROJECT_SOURCE_DIR}/docs/extending.md
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                   COMMENT "Bebal SDK API reference (build/docs/html/index.html)")
  set(BEBAL_DOXYFILE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.docs PARENT_SCOPE)
else()
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "docs: Doxygen was not found when configuring (Debian: apt-get install doxygen, then configure again)"
                    COMMAND ${CMAKE_COMMAND} -E false)
endif()
