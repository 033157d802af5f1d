# A program outside the tree, built against the installed SDK (tests/sdk/check_consumer.cmake).
cmake_minimum_required(VERSION 3.25)
project(bebal_sdk_consumer LANGUAGES CXX)
find_package(Bebal 0.2 CONFIG REQUIRED)
add_executable(sdk_consumer main.cpp)
target_link_libraries(sdk_consumer PRIVATE Bebal::core)
