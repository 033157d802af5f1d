bebal_add_test(tst_raycaster SOURCES tst_raycaster.cpp)
bebal_add_test(tst_mapbuilder SOURCES tst_mapbuilder.cpp LIBS opencv_core opencv_imgcodecs)
bebal_add_test(tst_world SOURCES tst_world.cpp)
bebal_add_test(tst_scenebuilder SOURCES tst_scenebuilder.cpp)
