# Reliability checks (issue 12; docs/reliability.md): kills, kills during saves, soaks and
# allocation counts. The long versions are scripted checks (tools/check-kill-resume,
# tools/soak); the tests here are their short versions.

# check_kill_resume: SIGKILLs `bebal evolve` (or the studio) and resumes it until it finishes.
add_executable(check_kill_resume killresume.cpp runfolder.h)
target_link_libraries(check_kill_resume PRIVATE bebal::core)
add_dependencies(check_kill_resume bebal)
add_dependencies(bebal_tests check_kill_resume) # the sanitizer builds build only bebal_tests
add_test(NAME kill_resume_cli
         COMMAND check_kill_resume --source ${PROJECT_SOURCE_DIR} --bebal $<TARGET_FILE:bebal> --runs 5 --generations 20 --seed 5)
set_tests_properties(kill_resume_cli PROPERTIES TIMEOUT 300)

if(BEBAL_BUILD_STUDIO)
  # The studio as a user drives it: Start, then after a kill Resume… (tools/check-kill-resume --studio).
  add_executable(studio_evolve_child studio_evolve_child.cpp)
  target_link_libraries(studio_evolve_child PRIVATE bebal_studio)
  add_dependencies(bebal_tests studio_evolve_child)
  add_test(NAME kill_resume_studio
           COMMAND check_kill_resume --source ${PROJECT_SOURCE_DIR} --bebal $<TARGET_FILE:bebal>
                   --studio $<TARGET_FILE:studio_evolve_child> --runs 3 --generations 20 --seed 6)
  set_tests_properties(kill_resume_studio PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# tst_killsave: SIGKILLs save_child while it saves run files (and, with the studio, the studio's
# documents) over and over; every file must stay whole.
add_executable(save_child save_child.cpp savecontent.h)
target_link_libraries(save_child PRIVATE bebal::core)
bebal_add_test(tst_killsave SOURCES tst_killsave.cpp runfolder.h savecontent.h)
target_compile_definitions(tst_killsave PRIVATE SAVE_CHILD="$<TARGET_FILE:save_child>")
add_dependencies(tst_killsave save_child)
if(BEBAL_BUILD_STUDIO)
  target_link_libraries(save_child PRIVATE bebal_studio)
  target_compile_definitions(save_child PRIVATE BEBAL_SAVE_CHILD_STUDIO)
  target_compile_definitions(tst_killsave PRIVATE BEBAL_SAVE_CHILD_STUDIO)
endif()

# tst_stepmallocs: trial steps of the real examples make no malloc at all (mallocmeter.cpp
# replaces malloc & co. for the whole process, shared libraries included).
bebal_add_test(tst_stepmallocs SOURCES tst_stepmallocs.cpp mallocmeter.cpp mallocmeter.h LIBS box2d::box2d)
set_target_properties(tst_stepmallocs PROPERTIES ENABLE_EXPORTS ON) # names in the backtraces

# soak: consecutive trials with random genes in one process, every step checked
# (tools/soak runs 10,000 per example; the test a short version).
add_executable(soak soak.cpp mallocmeter.cpp mallocmeter.h)
target_link_libraries(soak PRIVATE bebal::core box2d::box2d) # reads Box2D bodies (core/sim/world_internal.h)
set_target_properties(soak PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(bebal_tests soak)
add_test(NAME soak_short
         COMMAND soak --trials 200 --seed 3 --max-sim-time 30 --quiet ${PROJECT_SOURCE_DIR}/examples/construction/construction-4.exp
                 ${PROJECT_SOURCE_DIR}/examples/gripper/gripper.exp)
set_tests_properties(soak_short PROPERTIES TIMEOUT 300)
