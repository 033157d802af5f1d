# bebal-studio: the GUI. Everything but main.cpp is a static library so that tests can use it.
add_library(bebal_studio STATIC
  projectcopy.h projectcopy.cpp
  recoverystore.h recoverystore.cpp
  autosave.h autosave.cpp
  documentcontroller.h documentcontroller.cpp
  simulationhost.h simulationhost.cpp
  liveprogramupdater.h liveprogramupdater.cpp
  editorpanels.h editorpanels.cpp
  evolutionhost.h evolutionhost.cpp
  experimentcontroller.h experimentcontroller.cpp
  mainwindow.h mainwindow.cpp
  screenshotrunner.h screenshotrunner.cpp
)
target_link_libraries(bebal_studio PUBLIC bebal::widgets)

# Translations (SPEC §1, §11). lrelease compiles translations/bebal_<lang>.ts into the resource
# :/i18n/bebal_<lang>.qm of bebal_studio; UiLanguage installs it. `cmake --build build --target
# update_translations` runs lupdate over widgets/, app/studio/ and the live session's log lines
# (core/experiment/livesession.*) — not the rest of core/, whose diagnostics stay English, word for
# word the CLI's; the registry's texts are translated in widgets/registrytexts. Keep the core list
# in step with tools/check-translations.sh. translations/README.md says how to translate.
target_sources(bebal_studio PRIVATE uilanguage.h uilanguage.cpp)
file(GLOB BEBAL_STUDIO_TR_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/widgets/*.h ${PROJECT_SOURCE_DIR}/widgets/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${PROJECT_SOURCE_DIR}/core/experiment/livesession.h ${PROJECT_SOURCE_DIR}/core/experiment/livesession.cpp)
qt_add_translations(bebal_studio
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/bebal_sk.ts ${PROJECT_SOURCE_DIR}/translations/bebal_cs.ts
  SOURCES ${BEBAL_STUDIO_TR_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations absolute)

# Qt 6.4's qt_standard_project_setup() does not turn on AUTORCC: compile the icons explicitly.
qt_add_resources(BEBAL_STUDIO_RESOURCES ${PROJECT_SOURCE_DIR}/resources/bebal.qrc)
add_executable(bebal-studio main.cpp ${BEBAL_STUDIO_RESOURCES})
target_link_libraries(bebal-studio PRIVATE bebal_studio)
set_target_properties(bebal-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

install(TARGETS bebal-studio RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/bebal-studio.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/bebal.svg DESTINATION share/icons/hicolor/scalable/apps RENAME bebal-studio.svg)
