add_subdirectory(cli)
if(BEBAL_BUILD_STUDIO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
