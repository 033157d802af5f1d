# The experiment panel (SPEC §11): GA settings form, fitness chart, population table.
set(BEBAL_WIDGETS_EXPERIMENT_SOURCES)
foreach(unit chartexport fitnesschart comparisonchart comparisondialog heatmapview heatmapdialog populationmodel populationtable experimentsettingsform experimentpanel)
  list(APPEND BEBAL_WIDGETS_EXPERIMENT_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${unit}.h ${CMAKE_CURRENT_LIST_DIR}/${unit}.cpp)
endforeach()
