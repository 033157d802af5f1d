# Only in the MPI build (-DBEBAL_WITH_MPI=ON): measures what the MPI scaling model needs and
# prints the model (tools/bench/mpi-scaling/run drives it; docs/cluster.md).
add_executable(bench_mpi_scaling main.cpp)
target_link_libraries(bench_mpi_scaling PRIVATE bebal::mpi bebal::core MPI::MPI_CXX)
target_compile_definitions(bench_mpi_scaling PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
set_target_properties(bench_mpi_scaling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
