cmake_minimum_required(VERSION 3.25)

# Debian's LLVMConfig.cmake needs the C language enabled.
project(OCE VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "A constraint-based simulation environment for C++")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(OCE_CCACHE ccache)
if(OCE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # The sloppiness ccache needs to cache the sources that use a precompiled
  # header (the runtime's unit tests), as its manual says.
  set(_oce_ccache ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
                  ${OCE_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${_oce_ccache})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_oce_ccache})
endif()

option(OCE_BUILD_TESTS "Build the unit and lit tests" ON)
option(OCE_BUILD_SAMPLES "Build the samples" ON)
option(OCE_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
# Before any target: the sanitizer flags apply to everything compiled here.
include(Sanitizers)
include(OCEDependencies)
include(OCEViewer)
# OCE_FUZZ: libFuzzer targets of ocepp (test/fuzz, docs/fuzzing.md).
include(Fuzzing)

# The CMake functions users call (oce_add_executable); stdlib and samples use
# them from the build tree exactly as an installed package provides them.
set(OCE_OCEPP_TARGET ocepp)
include(OCEFunctions)

add_subdirectory(runtime)
add_subdirectory(ocepp)
add_subdirectory(stdlib)

# Before any add_test: the samples register theirs too.
if(OCE_BUILD_TESTS)
  enable_testing()
endif()
if(OCE_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(OCE_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(OCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(OCEPackage)
