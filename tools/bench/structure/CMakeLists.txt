add_executable(bench_structure main.cpp)
target_link_libraries(bench_structure PRIVATE bebal::core)
set_target_properties(bench_structure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(bench_structure PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
