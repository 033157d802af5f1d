add_executable(bench_evolve_threads main.cpp)
target_link_libraries(bench_evolve_threads PRIVATE bebal::evolve)
