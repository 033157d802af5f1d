add_subdirectory(cli)
if(BEBAL_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
