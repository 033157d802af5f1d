bebal_add_test(tst_geneticoperators SOURCES tst_geneticoperators.cpp)
bebal_add_test(tst_structureoperators SOURCES tst_structureoperators.cpp)
bebal_add_test(tst_evaluatorpool SOURCES tst_evaluatorpool.cpp syntheticevaluator.h)
bebal_add_test(tst_evolution SOURCES tst_evolution.cpp syntheticevaluator.h evolvetestutil.h)

# tst_resume kills a child process running an evolution, then resumes its run folder.
add_executable(evolve_child evolve_child.cpp syntheticevaluator.h)
target_link_libraries(evolve_child PRIVATE bebal::evolve)
bebal_add_test(tst_resume SOURCES tst_resume.cpp syntheticevaluator.h evolvetestutil.h)
target_compile_definitions(tst_resume PRIVATE EVOLVE_CHILD="$<TARGET_FILE:evolve_child>")
add_dependencies(tst_resume evolve_child)
# Faults on the real trial path: throwing and hanging custom behaviours, NaN and negative
# fitness, files changed during a run.
bebal_add_test(tst_faults SOURCES tst_faults.cpp evolvetestutil.h)
# bebal summarize's statistics against a hand computation; sweep specs, seeds and --set.
bebal_add_test(tst_summary SOURCES tst_summary.cpp)
# Confidence intervals and the Mann–Whitney U test against closed forms and tables.
bebal_add_test(tst_statistics SOURCES tst_statistics.cpp)
