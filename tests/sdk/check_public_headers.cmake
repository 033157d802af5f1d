# cmake -DCXX=… -DHEADERS="core/a.h|…" -DSOURCE_DIR=… -DWORK=… -DINCLUDES="qt1|qt2|…" -P check_public_headers.cmake
# Copies the public headers (core/CMakeLists.txt: BEBAL_PUBLIC_HEADERS) alone into WORK/bebal,
# laid out as the install lays them out, and compiles one file that includes them all with that
# folder and Qt's include directories only. Fails if they do not compile so (a public header
# includes one that is not public, or needs Box2D, OpenCV or muparser) or if any header they
# pull in is Box2D's, OpenCV's, muparser's or MPI's: those are linked privately.
string(REPLACE "|" ";" headers "${HEADERS}")
string(REPLACE "|" ";" qt_dirs "${INCLUDES}")
file(REMOVE_RECURSE ${WORK})
set(tu "// Every public header (tests/sdk).\n")
foreach(h IN LISTS headers)
  get_filename_component(dir ${h} DIRECTORY)
  file(COPY ${SOURCE_DIR}/${h} DESTINATION ${WORK}/bebal/${dir})
  string(APPEND tu "#include \"${h}\"\n")
endforeach()
file(WRITE ${WORK}/public_headers.cpp "${tu}")
set(args -std=c++23 -fPIC -fsyntax-only -H -I${WORK}/bebal)
foreach(dir IN LISTS qt_dirs)
  list(APPEND args -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${args} ${WORK}/public_headers.cpp RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the public headers do not compile alone, with only Qt's include directories:\n${err}")
endif()
# -H lists every header opened, one per line, after dots that give the depth.
string(REGEX MATCHALL "[^\n]*(box2d|opencv|muParser|mpi\\.h)[^\n]*" private "${err}")
if(private)
  list(JOIN private "\n" private)
  message(FATAL_ERROR "a public header includes a private dependency:\n${private}\n(full include tree:\n${err})")
endif()
list(LENGTH headers count)
message(STATUS "public headers: ${count} compile alone, with none of Box2D, OpenCV, muparser or MPI")
