# bebal-studio: the GUI. Everything but main.cpp is a static library so that tests can use it.
add_library(bebal_studio STATIC
  project.h
  projectloader.h projectloader.cpp
  worldposepatcher.h worldposepatcher.cpp
  documentcontroller.h documentcontroller.cpp
  simulationhost.h simulationhost.cpp
  editorpanels.h editorpanels.cpp
  mainwindow.h mainwindow.cpp
  screenshotrunner.h screenshotrunner.cpp
)
target_link_libraries(bebal_studio PUBLIC bebal::widgets)

# Qt 6.4's qt_standard_project_setup() does not turn on AUTORCC: compile the icons explicitly.
qt_add_resources(BEBAL_STUDIO_RESOURCES ${PROJECT_SOURCE_DIR}/resources/bebal.qrc)
add_executable(bebal-studio main.cpp ${BEBAL_STUDIO_RESOURCES})
target_link_libraries(bebal-studio PRIVATE bebal_studio)
set_target_properties(bebal-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

install(TARGETS bebal-studio RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/bebal-studio.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/bebal.svg DESTINATION share/icons/hicolor/scalable/apps RENAME bebal-studio.svg)
