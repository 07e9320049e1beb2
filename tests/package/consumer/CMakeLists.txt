# A project outside gnplab that uses its installed package: what tests/package/check_package.cmake
# builds against a fresh install (the package.consumer test).
cmake_minimum_required(VERSION 3.25)
project(gnplab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gnplab 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gnplab::experiment)
