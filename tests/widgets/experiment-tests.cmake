# Tests of the experiment panel (widgets/experiment-sources.cmake) and its studio side
# (app/studio: evolution host, experiment controller).
bebal_add_test(tst_experimentpanel SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_experimentpanel.cpp LIBS bebal_studio)
# Issue 14's analysis views: trends, run comparison, heat map, fitness breakdown; trial videos.
bebal_add_test(tst_analysis SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_analysis.cpp LIBS bebal::widgets)
bebal_add_test(tst_trialvideo SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_trialvideo.cpp LIBS bebal::widgets)
add_dependencies(tst_trialvideo bebal)
bebal_add_test(tst_studioanalysis SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_studioanalysis.cpp LIBS bebal_studio)
add_dependencies(tst_studioanalysis bebal-studio)
