# libFuzzer targets, one per loader (built only with -DBEBAL_FUZZ=ON and clang; run them with
# tools/fuzz SECONDS). Each fuzz_<target>.cpp defines bebal::fuzz::feed<Target>() and the
# libFuzzer entry point; tests/formats/tst_fuzzregressions.cpp replays tests/data/fuzz/<target>/*
# through the same functions in the normal build.
set(BEBAL_FUZZ_TARGETS behaviours varfile experimentfile worldfile playerconfig fitness checkpoint runlog validator)
add_custom_target(bebal_fuzz)
foreach(t ${BEBAL_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp fuzzsupport.h fuzztargets.h)
  target_link_libraries(fuzz_${t} PRIVATE bebal::core)
  target_compile_definitions(fuzz_${t} PRIVATE BEBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(bebal_fuzz fuzz_${t})
endforeach()
