add_library(bebal_formats STATIC
  diagnostic.h diagnostic.cpp
  nearestname.h nearestname.cpp
  varfile.h varfile.cpp
  experimentsyntax.h experimentsyntax.cpp
  experimentkeys.h experimentkeys.cpp
  experimentfile.h experimentfile.cpp
  behaviourdocument.h behaviourdocument.cpp
  stagetokenizer.h stagetokenizer.cpp
  worldparser.h worldparser.cpp
  worldsearchpath.h worldsearchpath.cpp
  worldloader.h worldloader.cpp
  worldfile.h worldfile.cpp
  playerconfig.h playerconfig.cpp
  textio.h textio.cpp
  worldposepatcher.h worldposepatcher.cpp
)
add_library(bebal::formats ALIAS bebal_formats)
target_link_libraries(bebal_formats PUBLIC bebal::settings Qt6::Core)
# The shipped world includes of a build tree (worldsearchpath.cpp; an installed Bebal finds its
# own relative to the program).
set_source_files_properties(worldsearchpath.cpp PROPERTIES COMPILE_DEFINITIONS "BEBAL_SOURCE_WORLDS=\"${PROJECT_SOURCE_DIR}/resources/worlds\"")
