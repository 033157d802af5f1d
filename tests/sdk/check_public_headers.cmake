# cmake -DCXX=… -DTU=… -DINCLUDES="a|b|…" -P check_public_headers.cmake
# Compiles TU (every public header, tests/sdk/CMakeLists.txt) with our include directory and
# Qt's only, and fails if it does not compile or if any header it pulls in is Box2D's, OpenCV's
# or muparser's: what an extension includes must build without them (they are linked privately).
string(REPLACE "|" ";" include_dirs "${INCLUDES}")
set(args -std=c++23 -fPIC -fsyntax-only -H)
foreach(dir IN LISTS include_dirs)
  list(APPEND args -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${args} ${TU} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the public headers do not compile with only Qt and bebal's include directory:\n${err}")
endif()
# -H lists every header opened, one per line, after dots that give the depth.
string(REGEX MATCHALL "[^\n]*(box2d|opencv|muParser|mpi\\.h)[^\n]*" private "${err}")
if(private)
  list(JOIN private "\n" private)
  message(FATAL_ERROR "a public header includes a private dependency:\n${private}\n(full include tree:\n${err})")
endif()
string(REGEX MATCHALL "\n\\.+ " opened "\n${err}")
list(LENGTH opened count)
message(STATUS "public headers: compiled, ${count} headers opened, none of Box2D, OpenCV, muparser or MPI")
