# Behaviour editor, undo commands, XML source view and variable table (SPEC §11).
foreach(unit itemtree itemtext symbolcatalog registrytexts paletteentry behaviourtreemodel behaviouredits editcommands valuedelegate behaviourpalette
             behavioureditor xmlhighlighter xmltextedit xmlsourceview
             genesettings variabletablemodel variablecommands variabletable)
  list(APPEND BEBAL_WIDGETS_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.h ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.cpp)
endforeach()
list(APPEND BEBAL_WIDGETS_EDITOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/itempath.h ${CMAKE_CURRENT_SOURCE_DIR}/registrytexts_catalogue.h)
