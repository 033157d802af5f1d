add_executable(bench_construction main.cpp resultschart.h resultschart.cpp)
target_link_libraries(bench_construction PRIVATE bebal::core Qt6::Gui)
set_target_properties(bench_construction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(bench_construction PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
