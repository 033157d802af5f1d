# Widget tests (offscreen). One list per area, like widgets/.
include(${CMAKE_CURRENT_SOURCE_DIR}/editor-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/view-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/translation-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment-tests.cmake)
# The studio and plugins (palette entries from a plugin, Preferences ▸ Plugins).
bebal_add_test(tst_pluginwidgets SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_pluginwidgets.cpp LIBS bebal::widgets)
target_compile_definitions(tst_pluginwidgets PRIVATE COMPASS_PLUGIN_PATH="$<TARGET_FILE:bebal_compass>")
add_dependencies(tst_pluginwidgets bebal_compass)
bebal_add_test(tst_studioplugins SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_studioplugins.cpp LIBS bebal_studio)
target_compile_definitions(tst_studioplugins PRIVATE COMPASS_PLUGIN_PATH="$<TARGET_FILE:bebal_compass>"
                           BEBAL_STUDIO="$<TARGET_FILE:bebal-studio>")
add_dependencies(tst_studioplugins bebal_compass bebal-studio)
