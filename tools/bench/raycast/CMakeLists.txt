add_executable(bench_raycast bench_raycast.cpp)
target_link_libraries(bench_raycast PRIVATE bebal::sim box2d::box2d)
