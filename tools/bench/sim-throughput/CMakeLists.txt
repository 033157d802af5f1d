# Simulator throughput, Bebal next to Enki. Enki is a dependency of this benchmark only: without
# it the benchmark is skipped; no product target ever links it.
find_path(BEBAL_ENKI_INCLUDE_DIR enki/PhysicalEngine.h)
find_library(BEBAL_ENKI_LIBRARY enki)
if(NOT BEBAL_ENKI_INCLUDE_DIR OR NOT BEBAL_ENKI_LIBRARY)
  message(STATUS "bench_sim_throughput skipped: Enki not found (Debian: apt-get install libenki-dev)")
  return()
endif()

add_executable(bench_sim_throughput main.cpp enkirun.h enkirun.cpp)
target_include_directories(bench_sim_throughput SYSTEM PRIVATE ${BEBAL_ENKI_INCLUDE_DIR})
target_link_libraries(bench_sim_throughput PRIVATE bebal::experiment bebal::sim bebal::control bebal::formats
                      ${BEBAL_ENKI_LIBRARY})
set_target_properties(bench_sim_throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# Counts the beams Bebal casts: every call of bebal::RayCaster::cast(Vec2, Vec2, double) const and
# of castBeyond(Vec2, Vec2, double, double) const, of castList and of castNearestFirst goes through the wrappers in main.cpp (GNU ld,
# gold and lld know --wrap).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(bench_sim_throughput PRIVATE "LINKER:--wrap=_ZNK5bebal9RayCaster4castENS_4Vec2ES1_d"
                      "LINKER:--wrap=_ZNK5bebal9RayCaster10castBeyondENS_4Vec2ES1_dd"
                      "LINKER:--wrap=_ZN5bebal9RayCaster8castListERKSt6vectorINS0_4ItemESaIS2_EENS_4Vec2ES7_d"
                      "LINKER:--wrap=_ZN5bebal9RayCaster16castNearestFirstERKSt6vectorINS0_4ItemESaIS2_EERKS1_IdSaIdEEdNS_4Vec2ESB_d")
endif()
