add_executable(bebal
  main.cpp
  commands.h
  console.h console.cpp
  validatecommand.cpp
  runcommand.cpp
  evolvecommand.cpp
  replaycommand.cpp
  sweepcommand.cpp
  summarizecommand.cpp
)
target_link_libraries(bebal PRIVATE bebal::core)
set_target_properties(bebal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS bebal RUNTIME DESTINATION bin)
