add_library(bebal_formats STATIC
  diagnostic.h diagnostic.cpp
  nearestname.h nearestname.cpp
  varfile.h varfile.cpp
  experimentsyntax.h experimentsyntax.cpp
  experimentkeys.h experimentkeys.cpp
  experimentfile.h experimentfile.cpp
  behaviourdocument.h behaviourdocument.cpp
  worldfile.h worldfile.cpp
  playerconfig.h playerconfig.cpp
  textio.h textio.cpp
  worldposepatcher.h worldposepatcher.cpp
)
add_library(bebal::formats ALIAS bebal_formats)
target_link_libraries(bebal_formats PUBLIC bebal::settings Qt6::Core)
