# Tests of the editing half of the studio (widgets/editor-sources.cmake).
foreach(t tst_behaviourtreemodel tst_behavioureditor tst_xmlsourceview tst_variabletablemodel)
  bebal_add_test(${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp LIBS bebal::widgets)
endforeach()
