# World view paint time and GUI responsiveness while a live session runs at full speed.
add_executable(bench_worldview_paint main.cpp)
target_link_libraries(bench_worldview_paint PRIVATE bebal::widgets)
target_compile_definitions(bench_worldview_paint PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_worldview_paint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
