bebal_add_test(tst_raycaster SOURCES tst_raycaster.cpp)
bebal_add_test(tst_mapbuilder SOURCES tst_mapbuilder.cpp LIBS opencv_core opencv_imgcodecs)
