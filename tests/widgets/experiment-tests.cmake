# Tests of the experiment panel (widgets/experiment-sources.cmake) and its studio side
# (app/studio: evolution host, experiment controller).
bebal_add_test(tst_experimentpanel SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_experimentpanel.cpp LIBS bebal_studio)
