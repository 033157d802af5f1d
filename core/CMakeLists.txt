# The core: one static library per floor, each linking only the floors below it
# (formats <- control <- sim <- experiment <- evolve). bebal::core is all of them.
add_subdirectory(formats)
add_subdirectory(control)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()

add_library(bebal_core INTERFACE)
add_library(bebal::core ALIAS bebal_core)
target_link_libraries(bebal_core INTERFACE bebal::formats bebal::control)
if(TARGET bebal_sim)
  target_link_libraries(bebal_core INTERFACE bebal::sim)
endif()
