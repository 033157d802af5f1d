# An out-of-tree Bebal plugin: a compass sensor, a behaviour steering by it, a fitness
# function and an abort condition. Build against an installed Bebal:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/bebal/is/installed && cmake --build build
# then: bebal evolve --plugin build/libbebal_compass.so -e compass.exp   (docs/extending.md)
cmake_minimum_required(VERSION 3.25)
project(BebalCompassPlugin LANGUAGES CXX)

# Inside Bebal's own build (tests) the plugin API target is already there.
if(TARGET bebal::plugin_api)
  set(BEBAL_PLUGIN_TARGET bebal::plugin_api)
else()
  find_package(Bebal 0.2 CONFIG REQUIRED)
  set(BEBAL_PLUGIN_TARGET Bebal::core)
endif()

add_library(bebal_compass MODULE compass.cpp)
set_target_properties(bebal_compass PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden CXX_STANDARD 23)
target_link_libraries(bebal_compass PRIVATE ${BEBAL_PLUGIN_TARGET})
