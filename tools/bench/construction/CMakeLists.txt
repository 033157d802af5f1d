add_executable(bench_construction main.cpp)
target_link_libraries(bench_construction PRIVATE bebal::core)
set_target_properties(bench_construction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(bench_construction PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
