# Opening anything in the studio: starter controllers (new controller dialog, new experiment
# wizard) and the Project dock listing a folder's files.
set(BEBAL_WIDGETS_PROJECT_SOURCES)
foreach(unit controllertexts robotchecklist templatelist newcontrollerdialog newexperimentwizard projectfilesmodel projectdock pluginsdialog)
  list(APPEND BEBAL_WIDGETS_PROJECT_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${unit}.h ${CMAKE_CURRENT_LIST_DIR}/${unit}.cpp)
endforeach()
