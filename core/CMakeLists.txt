# The core: one static library per floor, each linking only the floors below it
# (formats <- control <- sim <- experiment <- evolve, plugin). bebal::core is all of them.
add_subdirectory(formats)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(experiment)
add_subdirectory(evolve)
add_subdirectory(plugin)

add_library(bebal_core INTERFACE)
add_library(bebal::core ALIAS bebal_core)
target_link_libraries(bebal_core INTERFACE bebal::formats bebal::control bebal::sim bebal::experiment bebal::evolve bebal::plugin)
