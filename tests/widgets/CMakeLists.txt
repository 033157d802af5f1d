# Widget tests (offscreen). One list per area, like widgets/.
include(${CMAKE_CURRENT_SOURCE_DIR}/editor-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/view-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/translation-tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/experiment-tests.cmake)
