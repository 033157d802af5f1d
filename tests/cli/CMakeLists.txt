# Scenario tests: the real `bebal` binary on the real examples, headless.
bebal_add_test(tst_cli SOURCES tst_cli.cpp clitestsupport.h)
target_compile_definitions(tst_cli PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>")
add_dependencies(tst_cli bebal)
bebal_add_test(tst_stagecompat SOURCES tst_stagecompat.cpp clitestsupport.h)
target_compile_definitions(tst_stagecompat PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>")
add_dependencies(tst_stagecompat bebal)
# Faults through the real binary: a full disk (RLIMIT_FSIZE), robots starting inside obstacles,
# negative counts, negative fitness and changed files in replay.
bebal_add_test(tst_clifaults SOURCES tst_clifaults.cpp clitestsupport.h)
target_compile_definitions(tst_clifaults PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>")
add_dependencies(tst_clifaults bebal)
# bebal sweep and bebal summarize through the real binary: a sweep equals its runs alone, a
# killed sweep continues, the summary matches the runs' files, and every bad input's message.
bebal_add_test(tst_sweep SOURCES tst_sweep.cpp clitestsupport.h)
target_compile_definitions(tst_sweep PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>")
add_dependencies(tst_sweep bebal)
# The CLI's option helper (app/cli/options), in-process: declarations, values, messages, help.
bebal_add_test(tst_clioptions SOURCES tst_clioptions.cpp ${PROJECT_SOURCE_DIR}/app/cli/options.cpp ${PROJECT_SOURCE_DIR}/app/cli/console.cpp)
# The blend arbiter and structure genes through the real binary: run, evolve on 1 and 2 threads, replay.
bebal_add_test(tst_blendcli SOURCES tst_blendcli.cpp clitestsupport.h)
target_compile_definitions(tst_blendcli PRIVATE BEBAL_CLI="$<TARGET_FILE:bebal>")
add_dependencies(tst_blendcli bebal)
