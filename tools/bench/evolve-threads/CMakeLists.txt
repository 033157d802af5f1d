add_executable(bench_evolve_threads main.cpp)
target_link_libraries(bench_evolve_threads PRIVATE bebal::evolve)
set_target_properties(bench_evolve_threads PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
