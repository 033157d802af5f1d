bebal_add_test(tst_fitnessexpression SOURCES tst_fitnessexpression.cpp)
bebal_add_test(tst_devicecheck SOURCES tst_devicecheck.cpp)
bebal_add_test(tst_construction SOURCES tst_construction.cpp)
bebal_add_test(tst_runlength SOURCES tst_runlength.cpp)
bebal_add_test(tst_movementlog SOURCES tst_movementlog.cpp)
# The live session on its own QThread (core code: also built in the headless and tsan presets).
bebal_add_test(tst_livesession SOURCES tst_livesession.cpp sessionfixture.h)
bebal_add_test(tst_controllertemplate SOURCES tst_controllertemplate.cpp)
bebal_add_test(tst_startposes SOURCES tst_startposes.cpp)
# The session's timeline, live fitness, seeking and breakpoints (issue 14), against headless trials.
bebal_add_test(tst_livedebug SOURCES tst_livedebug.cpp sessionfixture.h)
bebal_add_test(tst_fitnessbreakdown SOURCES tst_fitnessbreakdown.cpp)
bebal_add_test(tst_heatmap SOURCES tst_heatmap.cpp)
# Finding and loading a project's files, and experiments from in-memory documents (issue 10).
bebal_add_test(tst_projectloader SOURCES tst_projectloader.cpp)
