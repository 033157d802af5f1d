cmake_minimum_required(VERSION 3.25)
project(BebalStudio VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Design and evolve behaviour-based robot controllers")

option(BEBAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BEBAL_SANITIZE_THREAD "Build with ThreadSanitizer (see the tsan preset and tools/tsan.supp)" OFF)
option(BEBAL_BUILD_TESTS "Build the tests (top level only)" ${PROJECT_IS_TOP_LEVEL})
option(BEBAL_BUILD_STUDIO "Build the Qt Widgets studio" ON)
# MPI evaluation (`mpirun -np N bebal evolve`, docs/cluster.md): needs an MPI (Debian:
# libopenmpi-dev openmpi-bin; tools/install-deps.sh --mpi). The default build has no MPI in it.
option(BEBAL_WITH_MPI "Build bebal with MPI master-worker evaluation (mpirun -np N bebal evolve)" OFF)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
if(BEBAL_BUILD_STUDIO)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts Svg LinguistTools)
endif()
find_package(box2d 2.4 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(muparser REQUIRED CONFIG)
find_package(Threads REQUIRED)
if(BEBAL_WITH_MPI)
  find_package(MPI 3.0 REQUIRED COMPONENTS CXX)
endif()
qt_standard_project_setup()
include(GNUInstallDirs)
# The core floors are static libraries linked whole into one shared library (core/CMakeLists.txt).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed programs find libbebal beside them ($ORIGIN/../lib) and their resources in
# ../share/bebal: the installed tree can be moved anywhere (docs/extending.md).
file(RELATIVE_PATH BEBAL_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${BEBAL_BIN_TO_LIB}")

# Settings every bebal target shares.
add_library(bebal_settings INTERFACE)
add_library(bebal::settings ALIAS bebal_settings)
target_compile_features(bebal_settings INTERFACE cxx_std_23)
target_compile_options(bebal_settings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       -Wnon-virtual-dtor -Wold-style-cast -Wno-old-style-cast)
target_compile_definitions(bebal_settings INTERFACE QT_NO_CAST_FROM_ASCII QT_NO_CONTEXTLESS_CONNECT
                           QT_NO_KEYWORDS BEBAL_VERSION="${PROJECT_VERSION}")
target_include_directories(bebal_settings INTERFACE ${PROJECT_SOURCE_DIR})
if(BEBAL_SANITIZE)
  # UBSan findings stop the program (and fail the test) instead of printing and going on.
  target_compile_options(bebal_settings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(bebal_settings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(BEBAL_SANITIZE_THREAD)
  target_compile_options(bebal_settings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(bebal_settings INTERFACE -fsanitize=thread)
endif()

add_subdirectory(core)
if(BEBAL_BUILD_STUDIO)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
include(cmake/BebalInstall.cmake)

# Fuzzing (tests/fuzz, tools/fuzz): every core target is built with coverage instrumentation
# and ASan + UBSan, and the libFuzzer targets link libFuzzer's main. Clang only; a build
# directory of its own (tools/fuzz uses build-fuzz).
option(BEBAL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; see tools/fuzz)" OFF)
if(BEBAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BEBAL_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # libstdc++ 12 offers <expected> only where __cpp_concepts >= 202002; clang 16 implements
  # what it needs (P0848) yet reports 201907, so tell libstdc++ so. Clang 14 cannot compile it.
  include(CheckCXXSourceCompiles)
  set(bebal_expected_check "#include <expected>
#include <type_traits>
static_assert(std::is_trivially_destructible_v<std::expected<int, int>>);
int main() { std::expected<int, int> e = 1; return *e - 1; }")
  set(CMAKE_REQUIRED_FLAGS "-std=c++2b")
  check_cxx_source_compiles("${bebal_expected_check}" BEBAL_FUZZ_HAS_EXPECTED)
  if(NOT BEBAL_FUZZ_HAS_EXPECTED)
    set(bebal_concepts -U__cpp_concepts -D__cpp_concepts=202002L -Wno-builtin-macro-redefined)
    list(JOIN bebal_concepts " " CMAKE_REQUIRED_FLAGS)
    string(PREPEND CMAKE_REQUIRED_FLAGS "-std=c++2b ")
    check_cxx_source_compiles("${bebal_expected_check}" BEBAL_FUZZ_HAS_EXPECTED_WITH_CONCEPTS)
    if(NOT BEBAL_FUZZ_HAS_EXPECTED_WITH_CONCEPTS)
      message(FATAL_ERROR "BEBAL_FUZZ: this clang cannot compile std::expected; use clang 16 or later (tools/install-deps.sh --fuzz)")
    endif()
    target_compile_options(bebal_settings INTERFACE ${bebal_concepts})
  endif()
  unset(CMAKE_REQUIRED_FLAGS)
  target_compile_options(bebal_settings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-unknown-warning-option)
  target_link_options(bebal_settings INTERFACE -fsanitize=address,undefined)
  add_subdirectory(tests/fuzz)
endif()

if(BEBAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # Benchmarks print figures and ratios; they are programs, never tests.
  add_subdirectory(tools/bench)
endif()
