cmake_minimum_required(VERSION 3.25)
project(BebalStudio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Design and evolve behaviour-based robot controllers")

option(BEBAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BEBAL_SANITIZE_THREAD "Build with ThreadSanitizer (see the tsan preset and tools/tsan.supp)" OFF)
option(BEBAL_BUILD_TESTS "Build the tests (top level only)" ${PROJECT_IS_TOP_LEVEL})
option(BEBAL_BUILD_STUDIO "Build the Qt Widgets studio" ON)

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
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(muparser REQUIRED CONFIG)
qt_standard_project_setup()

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

if(BEBAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # Benchmarks print figures and ratios; they are programs, never tests.
  add_subdirectory(tools/bench)
endif()
