# Tests of the experiment panel (widgets/experiment-sources.cmake) and its studio side
# (app/studio: evolution host, experiment controller).
if(TARGET bebal_studio AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tst_experimentpanel.cpp)
  set(_bebal_experiment_extra)
  get_target_property(_bebal_studio_sources bebal_studio SOURCES)
  if(NOT "${_bebal_studio_sources}" MATCHES "evolutionhost")
    # Until the studio library lists them, compile the experiment side into the test.
    foreach(unit documentexperiment evolutionhost experimentcontroller)
      list(APPEND _bebal_experiment_extra ${PROJECT_SOURCE_DIR}/app/studio/${unit}.h ${PROJECT_SOURCE_DIR}/app/studio/${unit}.cpp)
    endforeach()
  endif()
  bebal_add_test(tst_experimentpanel SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_experimentpanel.cpp ${_bebal_experiment_extra}
                 LIBS bebal_studio)
endif()
