# Reusable Qt widgets of the studio. One source list per area, so they can grow apart:
#   editor-sources.cmake  behaviour tree model/editor, undo commands, XML source view, variable table
#   view-sources.cmake    world view and painter, robot inspector, log console, simulation controls
#   experiment-sources.cmake  GA settings form, fitness chart, population table, experiment panel
#   project-sources.cmake starter controllers (new controller dialog, new experiment wizard), Project dock
set(BEBAL_WIDGETS_EDITOR_SOURCES)
set(BEBAL_WIDGETS_VIEW_SOURCES)
include(${CMAKE_CURRENT_SOURCE_DIR}/editor-sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/view-sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment-sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/project-sources.cmake)
add_library(bebal_widgets STATIC ${BEBAL_WIDGETS_EDITOR_SOURCES} ${BEBAL_WIDGETS_VIEW_SOURCES} ${BEBAL_WIDGETS_EXPERIMENT_SOURCES}
            ${BEBAL_WIDGETS_PROJECT_SOURCES})
add_library(bebal::widgets ALIAS bebal_widgets)
target_link_libraries(bebal_widgets PUBLIC bebal::core Qt6::Widgets Qt6::Charts Qt6::Svg)
