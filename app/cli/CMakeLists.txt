add_executable(bebal
  main.cpp
  commands.h
  console.h console.cpp
  options.h options.cpp
  pluginoption.h pluginoption.cpp
  validatecommand.cpp
  runcommand.cpp
  evolvecommand.cpp
  evolveprogress.h evolveprogress.cpp
  replaycommand.cpp
  sweepcommand.cpp
  summarizecommand.cpp
)
target_link_libraries(bebal PRIVATE bebal::core)
# `bebal run --video` paints with the studio's world painter (widgets/trialvideo): only when
# the studio is built; a headless build's bebal says so.
if(BEBAL_BUILD_STUDIO)
  target_link_libraries(bebal PRIVATE bebal::widgets)
  target_compile_definitions(bebal PRIVATE BEBAL_WITH_VIDEO=1)
endif()
if(BEBAL_WITH_MPI)
  target_sources(bebal PRIVATE mpicommands.h mpicommands.cpp)
  target_link_libraries(bebal PRIVATE bebal::mpi)
  target_compile_definitions(bebal PRIVATE BEBAL_WITH_MPI=1)
endif()
set_target_properties(bebal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS bebal RUNTIME DESTINATION bin)
