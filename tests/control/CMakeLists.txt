bebal_add_test(tst_registry SOURCES tst_registry.cpp)
bebal_add_test(tst_validator SOURCES tst_validator.cpp)
bebal_add_test(tst_controller SOURCES tst_controller.cpp scriptedrobot.h)
bebal_add_test(tst_blend SOURCES tst_blend.cpp scriptedrobot.h)
