# Benchmarks: small programs that print timings and ratios (tests never assert time).
foreach(bench evolve-threads raycast sim-throughput plugin-overhead structure)
  add_subdirectory(${bench})
endforeach()
# These two draw (charts, the world view): they need Qt Gui, which the headless build leaves out.
if(BEBAL_BUILD_STUDIO)
  add_subdirectory(construction)
  add_subdirectory(worldview-paint)
endif()
# MPI scaling (only in the MPI build).
if(BEBAL_WITH_MPI)
  add_subdirectory(mpi-scaling)
endif()
