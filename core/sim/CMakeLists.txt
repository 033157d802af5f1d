# The simulator floor. OpenCV stays private: only mapbuilder.cpp includes it (ARCHITECTURE.md).
add_library(bebal_sim STATIC
  geometry.h
  raycaster.h
  raycaster.cpp
  mapbuilder.h
  mapbuilder.cpp
  colours.h colours.cpp
  scene.h
  scenebuilder.h scenebuilder.cpp
  scenesummary.h scenesummary.cpp
  bodygrid.h bodygrid.cpp
  simrobot.h simrobot.cpp
  world.h world.cpp
  snapshot.h snapshot.cpp
)
add_library(bebal::sim ALIAS bebal_sim)
target_link_libraries(bebal_sim
  PUBLIC bebal::settings bebal::control box2d::box2d Qt6::Core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
