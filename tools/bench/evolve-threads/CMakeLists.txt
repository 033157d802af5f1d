add_executable(bench_evolve_threads main.cpp)
target_link_libraries(bench_evolve_threads PRIVATE bebal::core)
set_target_properties(bench_evolve_threads PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(bench_evolve_threads PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
