# Tests of the watching half of the studio (widgets/view-sources.cmake, app/studio). The
# LiveSession they drive (core/experiment, no widgets) is tested in tests/experiment.
bebal_add_test(tst_viewdetail SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_viewdetail.cpp LIBS bebal::widgets)
bebal_add_test(tst_worldview SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_worldview.cpp ${PROJECT_SOURCE_DIR}/tests/experiment/sessionfixture.h
               LIBS bebal::widgets)
foreach(t tst_studioproject tst_studioscreenshot tst_liveedit tst_studiorecovery tst_studiowindow tst_studioopen)
  bebal_add_test(${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp LIBS bebal_studio)
  add_dependencies(${t} bebal-studio)
endforeach()
# Timeline, trial status, breakpoints (issue 14): widgets against a live session, and the main window.
bebal_add_test(tst_timeline SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_timeline.cpp ${PROJECT_SOURCE_DIR}/tests/experiment/sessionfixture.h
               LIBS bebal_studio)
