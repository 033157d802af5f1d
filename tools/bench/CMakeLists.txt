# Benchmarks: small programs that print timings and ratios (tests never assert time).
foreach(bench evolve-threads raycast sim-throughput construction worldview-paint)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench}/CMakeLists.txt)
    add_subdirectory(${bench})
  endif()
endforeach()
