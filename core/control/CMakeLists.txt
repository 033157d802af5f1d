add_library(bebal_control STATIC
  registry.h registry.cpp
  worldreader.h
  registrymarkdown.h registrymarkdown.cpp
  robotio.h
  program.h
  random.h
  custombehaviour.h
  validator.h validator.cpp
  builtins.h builtins.cpp
  approachblock.h approachblock.cpp
  prioritycontroller.h prioritycontroller.cpp
  controllerstructure.h controllerstructure.cpp
  threadhandoff.h threadhandoff.cpp
)
add_library(bebal::control ALIAS bebal_control)
target_link_libraries(bebal_control PUBLIC bebal::formats Qt6::Core)
