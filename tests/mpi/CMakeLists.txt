# MPI evaluation through the real binary and the real mpirun (only with -DBEBAL_WITH_MPI=ON):
# identical to the threaded run, killed ranks resume to identical results, sweeps over ranks.
bebal_add_test(tst_mpi SOURCES tst_mpi.cpp)
target_compile_definitions(tst_mpi PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>" BEBAL_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                           COMPASS_PLUGIN_PATH="$<TARGET_FILE:bebal_compass>")
add_dependencies(tst_mpi bebal bebal_compass)
set_tests_properties(tst_mpi PROPERTIES TIMEOUT 900 LABELS mpi)
