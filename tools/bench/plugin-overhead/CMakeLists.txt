add_executable(bench_plugin_overhead main.cpp)
target_link_libraries(bench_plugin_overhead PRIVATE bebal::core)
set_target_properties(bench_plugin_overhead PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(bench_plugin_overhead PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The compass example is built with the tests (tests/plugin); without them, pass --plugin FILE.
if(TARGET bebal_compass)
  target_compile_definitions(bench_plugin_overhead PRIVATE BEBAL_COMPASS_PLUGIN="$<TARGET_FILE:bebal_compass>")
  add_dependencies(bench_plugin_overhead bebal_compass)
endif()
