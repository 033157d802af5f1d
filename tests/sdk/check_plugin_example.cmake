# cmake -DPREFIX=… -DWORK=… -DGENERATOR=… -DCXX=… -P check_plugin_example.cmake
# Issue 10's "done when", as a user does it: copy the installed plugin example
# (share/bebal/examples/plugin-compass) to a folder of one's own, build it there against the
# installed SDK with find_package(Bebal) (into build/, where its compass.exp's PLUGINS line looks),
# then, with the installed programs and no --plugin: `bebal validate --list compass.exp` lists
# the plugin's sensor, behaviour and fitness function, `bebal evolve` evolves with it, and the
# installed studio evolves it for a generation and takes a screenshot.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${PREFIX}/share/bebal/examples/plugin-compass DESTINATION ${WORK})
set(example ${WORK}/plugin-compass)
file(REMOVE_RECURSE ${example}/build ${example}/log)

execute_process(COMMAND ${CMAKE_COMMAND} -S ${example} -B ${example}/build -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
                        -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the installed plugin example with find_package(Bebal) failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${example}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the plugin example against the installed SDK failed:\n${out}\n${err}")
endif()
if(NOT EXISTS ${example}/build/libbebal_compass.so)
  message(FATAL_ERROR "the example's build made no build/libbebal_compass.so (its compass.exp's PLUGINS names that file)")
endif()

# Nothing but the installed tree: no plugin path from the environment.
set(ENV{BEBAL_PLUGIN_PATH} "")
set(ENV{BEBAL_WORLD_PATH} "")
execute_process(COMMAND ${PREFIX}/bin/bebal validate --list ${example}/compass.exp WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bebal validate --list compass.exp failed (exit ${rc}):\n${out}\n${err}")
endif()
foreach(entry "  compass — magnetic compass" "head_towards" "NORTHNESS [fitness function]" "ALL_IN_GOAL")
  string(FIND "${out}" "${entry}" at)
  if(at LESS 0)
    message(FATAL_ERROR "bebal validate --list compass.exp does not list '${entry}':\n${out}")
  endif()
endforeach()

execute_process(COMMAND ${PREFIX}/bin/bebal evolve -e compass.exp --generations 2 --threads 2 --quiet WORKING_DIRECTORY ${example}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed bebal evolve -e compass.exp failed (exit ${rc}):\n${out}\n${err}")
endif()
file(READ ${example}/log/compass/run_0001/run.log runlog)
if(runlog MATCHES "failed")
  message(FATAL_ERROR "a trial failed in the evolution with the plugin:\n${runlog}")
endif()
message(STATUS "bebal evolve with the plugin: ${out}")

if(EXISTS ${PREFIX}/bin/bebal-studio)
  set(ENV{QT_QPA_PLATFORM} offscreen)
  execute_process(COMMAND ${PREFIX}/bin/bebal-studio --evolve-generations 1 compass.exp --screenshot ${WORK}/studio.png
                  WORKING_DIRECTORY ${example} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/studio.png)
    message(FATAL_ERROR "the installed studio could not evolve compass.exp (exit ${rc}):\n${out}\n${err}")
  endif()
  if(err MATCHES "unknown sensor|PLUGINS|cannot open")
    message(FATAL_ERROR "the installed studio did not load the example's plugin:\n${err}")
  endif()
endif()
