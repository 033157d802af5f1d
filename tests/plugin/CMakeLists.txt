# The test plugins: one shared library per variant of testplugin.cpp (a good one, and one per
# way a plugin can be wrong), and the compass example built in-tree.
set(bebal_test_plugins good noentry wrongversion duplicate throws fails badgroup crash)
set(bebal_test_plugin_definitions)
set(variant 1)
foreach(p ${bebal_test_plugins})
  add_library(tp_${p} MODULE testplugin.cpp)
  set_target_properties(tp_${p} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(tp_${p} PRIVATE bebal::plugin_api)
  target_compile_definitions(tp_${p} PRIVATE TP_VARIANT=${variant})
  string(TOUPPER ${p} upper)
  list(APPEND bebal_test_plugin_definitions TP_${upper}_PATH="$<TARGET_FILE:tp_${p}>")
  math(EXPR variant "${variant} + 1")
endforeach()
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/plugin-compass ${CMAKE_CURRENT_BINARY_DIR}/plugin-compass)

# Loads a plugin and runs a trial of a world and controller with it: the crash test's process.
add_executable(plugin_trial_child plugin_trial_child.cpp)
target_link_libraries(plugin_trial_child PRIVATE bebal::core)
add_dependencies(bebal_tests plugin_trial_child)

bebal_add_test(tst_plugins SOURCES tst_plugins.cpp)
target_compile_definitions(tst_plugins PRIVATE ${bebal_test_plugin_definitions}
                           COMPASS_PLUGIN_PATH="$<TARGET_FILE:bebal_compass>"
                           PLUGIN_TRIAL_CHILD="$<TARGET_FILE:plugin_trial_child>")
add_dependencies(tst_plugins plugin_trial_child bebal)
foreach(p ${bebal_test_plugins})
  add_dependencies(tst_plugins tp_${p})
endforeach()
add_dependencies(tst_plugins bebal_compass)
