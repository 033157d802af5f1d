bebal_add_test(tst_diagnostic SOURCES tst_diagnostic.cpp)
foreach(t tst_textio tst_varfile tst_experimentfile tst_behaviourdocument tst_worldfile tst_playerconfig)
  bebal_add_test(${t} SOURCES ${t}.cpp)
endforeach()
# Replays tests/data/fuzz/<target>/* through the libFuzzer targets' entry points (tests/fuzz).
bebal_add_test(tst_fuzzregressions SOURCES tst_fuzzregressions.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_behaviours.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_varfile.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_experimentfile.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_worldfile.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_playerconfig.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_fitness.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_checkpoint.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_runlog.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_validator.cpp)
target_compile_definitions(tst_fuzzregressions PRIVATE BEBAL_FUZZ_NO_MAIN)
# The studio's pose edits written into Stage world text (core/formats/worldposepatcher).
bebal_add_test(tst_worldposepatcher SOURCES tst_worldposepatcher.cpp)
