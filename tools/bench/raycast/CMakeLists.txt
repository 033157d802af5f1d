add_executable(bench_raycast bench_raycast.cpp)
target_link_libraries(bench_raycast PRIVATE bebal::sim box2d::box2d)
set_target_properties(bench_raycast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
