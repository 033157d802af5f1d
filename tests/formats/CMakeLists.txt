bebal_add_test(tst_diagnostic SOURCES tst_diagnostic.cpp)
foreach(t tst_varfile tst_experimentfile tst_behaviourdocument tst_worldfile tst_playerconfig)
  bebal_add_test(${t} SOURCES ${t}.cpp)
endforeach()
