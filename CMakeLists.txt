cmake_minimum_required(VERSION 3.25)
project(gnplab VERSION 0.1.0 DESCRIPTION "Genetic Network Programming with Fuzzy-RL nodes for robot soccer" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GNPLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests and benchmarks only for gnplab's own build, not for a project that adds it as a subdirectory.
option(GNPLAB_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(GNPLAB_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(GNPLAB_WITH_RENDER "Draw pictures (OSMesa, libpng, Graphviz); OFF: runs write their numbers only" ON)
option(GNPLAB_WERROR "Treat compiler warnings as errors" OFF)
option(GNPLAB_TSAN "Build with ThreadSanitizer (the parallel evaluator's race check)" OFF)
option(GNPLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; with AddressSanitizer and UBSan)" OFF)
# MPI (Open MPI): `mpirun -np N gnplab ...` spreads evaluations and runs over N ranks. On by
# default where its headers are installed (libopenmpi-dev); without it gnplab runs in one process.
# The C API only, called from C++: not MPI's deprecated C++ bindings (MPI_CXX_SKIP_MPICXX).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
option(GNPLAB_WITH_MPI "Run under mpirun across ranks (Open MPI)" ${MPI_CXX_FOUND})
option(GNPLAB_WITH_PYTHON "Build the gnplab Python package (pybind11, numpy)" ${PROJECT_IS_TOP_LEVEL})
# install() and gnplabConfig.cmake (find_package(gnplab) in another project): not for a project
# that adds gnplab as a subdirectory, unless it asks.
option(GNPLAB_INSTALL "Install gnplab's libraries, headers, command, CMake package and Python package" ${PROJECT_IS_TOP_LEVEL})

# build/gnplab, build/gnplab_unit_tests, ... : every executable lands at the top of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The libraries are static; a Python extension module (a shared object) links them.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

add_library(gnplab_warnings INTERFACE)
target_compile_options(gnplab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(GNPLAB_WERROR)
  target_compile_options(gnplab_warnings INTERFACE -Werror)
endif()
# Results must not depend on whether the compiler fuses a*b + c into one rounding (an FMA
# target, another compiler version): tests/golden/golden_test.cpp pins them.
add_compile_options(-ffp-contract=off)
if(GNPLAB_SANITIZE OR GNPLAB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GNPLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GNPLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14; tools/fuzz.sh does")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()
if(GNPLAB_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GnplabDependencies)

# One library per layer (docs/architecture.md), each also named gnplab::LAYER; includes are
# written from the repository root ("sim/world.hpp"), so the folder of every concept is
# visible at its use. Installed, the headers are under include/gnplab/.
function(gnplab_layer target name)
  add_library(gnplab::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gnplab>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:gnplab_warnings>)
endfunction()
if(GNPLAB_BUILD_TESTS)
  enable_testing()  # before python/, which adds its pytest files as tests
endif()
add_subdirectory(distributed)
add_subdirectory(sim)
add_subdirectory(controllers)
add_subdirectory(evolution)
if(GNPLAB_WITH_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(tools)
if(GNPLAB_WITH_PYTHON)
  add_subdirectory(python)
endif()
# gnplab::gnplab: every layer (it links the top one).
add_library(gnplab_all INTERFACE)
set_target_properties(gnplab_all PROPERTIES EXPORT_NAME gnplab)
target_link_libraries(gnplab_all INTERFACE gnplab_experiment)
add_library(gnplab::gnplab ALIAS gnplab_all)
if(GNPLAB_INSTALL)
  include(GnplabPackage)
endif()

if(GNPLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GNPLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
