# The watching half of the studio: world view, robot inspector, log console, simulation toolbar.
set(BEBAL_WIDGETS_VIEW_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/trailbuffer.h
  ${CMAKE_CURRENT_LIST_DIR}/viewdetail.h ${CMAKE_CURRENT_LIST_DIR}/viewdetail.cpp
  ${CMAKE_CURRENT_LIST_DIR}/worldpainter.h ${CMAKE_CURRENT_LIST_DIR}/worldpainter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/worldview.h ${CMAKE_CURRENT_LIST_DIR}/worldview.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robotinspector.h ${CMAKE_CURRENT_LIST_DIR}/robotinspector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/logconsole.h ${CMAKE_CURRENT_LIST_DIR}/logconsole.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simcontrols.h ${CMAKE_CURRENT_LIST_DIR}/simcontrols.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trialstatus.h ${CMAKE_CURRENT_LIST_DIR}/trialstatus.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timelineview.h ${CMAKE_CURRENT_LIST_DIR}/timelineview.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timelinepanel.h ${CMAKE_CURRENT_LIST_DIR}/timelinepanel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/breakpointpanel.h ${CMAKE_CURRENT_LIST_DIR}/breakpointpanel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/watchpanel.h ${CMAKE_CURRENT_LIST_DIR}/watchpanel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trialvideo.h ${CMAKE_CURRENT_LIST_DIR}/trialvideo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/videoexportdialog.h ${CMAKE_CURRENT_LIST_DIR}/videoexportdialog.cpp
)
