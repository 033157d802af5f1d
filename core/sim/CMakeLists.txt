# The simulator floor. OpenCV stays private: only mapbuilder.cpp includes it (ARCHITECTURE.md).
add_library(bebal_sim STATIC
  geometry.h
  raycaster.h
  raycaster.cpp
  clearancemap.h clearancemap.cpp
  mapbuilder.h
  mapbuilder.cpp
  colours.h colours.cpp
  scene.h
  scenebuilder.h scenebuilder.cpp
  scenesummary.h scenesummary.cpp
  bodygrid.h bodygrid.cpp
  simrobot.h simrobot.cpp
  sonarcone.h sonarcone.cpp
  stageblobfinder.h stageblobfinder.cpp
  wallline.h wallline.cpp
  world.h world.cpp
  simworldreader.h simworldreader.cpp
  snapshot.h snapshot.cpp
)
add_library(bebal::sim ALIAS bebal_sim)
# Box2D is private too: no header of the sim floor names a Box2D type (World and SimRobot keep
# their Box2D objects behind opaque handles; core/sim/world_internal.h, not installed, opens them
# for the floor's own sources and the tests; tests/sdk checks the public headers).
target_link_libraries(bebal_sim
  PUBLIC bebal::settings bebal::control Qt6::Core
  PRIVATE box2d::box2d opencv_core opencv_imgproc opencv_imgcodecs)

# Box2D's per-phase profiling timers (gettimeofday, ~15 per b2World::Step) are replaced by free
# ones where that takes effect: the probe steps a real b2World with the replacement linked in and
# checks its profile reads zero. Elsewhere the replacement is left out (no ODR games) and Box2D
# steps cost a little more; World::box2dTimersAreFree() and the benchmarks say which it is.
try_run(BEBAL_BOX2D_TIMER_PROBE_RUN BEBAL_BOX2D_TIMER_PROBE_COMPILES
        ${CMAKE_CURRENT_BINARY_DIR}/box2d-timer-probe ${CMAKE_CURRENT_SOURCE_DIR}/box2dtimerprobe.cpp
        CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}"
        LINK_LIBRARIES box2d::box2d
        CXX_STANDARD 20
        COMPILE_OUTPUT_VARIABLE BEBAL_BOX2D_TIMER_PROBE_OUTPUT)
if(BEBAL_BOX2D_TIMER_PROBE_COMPILES AND BEBAL_BOX2D_TIMER_PROBE_RUN EQUAL 0)
  message(STATUS "Box2D profiling timers: replaced (probe: b2World::Step's profile reads zero)")
  target_compile_definitions(bebal_sim PRIVATE BEBAL_BOX2D_TIMERS_REPLACED=1)
else()
  message(WARNING "Box2D profiling timers: the replacement does not take effect with this Box2D "
                  "(probe compiled: ${BEBAL_BOX2D_TIMER_PROBE_COMPILES}, exit: ${BEBAL_BOX2D_TIMER_PROBE_RUN}); "
                  "left out. Box2D steps keep their gettimeofday calls.")
  target_compile_definitions(bebal_sim PRIVATE BEBAL_BOX2D_TIMERS_REPLACED=0)
endif()

# Box2D's time of impact (core/sim/box2dtoireplacement.h): a shortcut that answers "no impact" at
# once for a body provably clear of a wall edge over the step, and hands every other call to the
# library's own b2TimeOfImpact (dlsym RTLD_NEXT), so every step stays bit for bit Box2D's. Put in
# only where the probe finds that a real b2World::Step calls it, that it finds the library's
# function and that continuous collision still stops a box fired at a wall.
try_run(BEBAL_BOX2D_TOI_PROBE_RUN BEBAL_BOX2D_TOI_PROBE_COMPILES
        ${CMAKE_CURRENT_BINARY_DIR}/box2d-toi-probe ${CMAKE_CURRENT_SOURCE_DIR}/box2dtoiprobe.cpp
        CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}"
        LINK_LIBRARIES box2d::box2d ${CMAKE_DL_LIBS}
        CXX_STANDARD 20
        COMPILE_OUTPUT_VARIABLE BEBAL_BOX2D_TOI_PROBE_OUTPUT)
if(BEBAL_BOX2D_TOI_PROBE_COMPILES AND BEBAL_BOX2D_TOI_PROBE_RUN EQUAL 0)
  message(STATUS "Box2D time of impact: shortcut in (probe: Step calls it, the library's function found)")
  target_compile_definitions(bebal_sim PRIVATE BEBAL_BOX2D_TOI_REPLACED=1)
  target_link_libraries(bebal_sim PRIVATE ${CMAKE_DL_LIBS})
else()
  message(WARNING "Box2D time of impact: the shortcut does not take effect with this Box2D "
                  "(probe compiled: ${BEBAL_BOX2D_TOI_PROBE_COMPILES}, exit: ${BEBAL_BOX2D_TOI_PROBE_RUN}); "
                  "left out. Continuous collision runs Box2D's own time of impact for every contact.")
  target_compile_definitions(bebal_sim PRIVATE BEBAL_BOX2D_TOI_REPLACED=0)
endif()
