cmake_minimum_required(VERSION 3.20)
project(meo VERSION 0.1.0 LANGUAGES C CXX)

option(MEO_WITH_TORCH "Build the diffusion infill layer (libtorch)" ON)
option(MEO_WITH_CURL "Build the LLM client layer (libcurl)" ON)
option(MEO_BUILD_TESTS "Build the tests" ON)
option(MEO_BUILD_TOOLS "Build the meo command-line tool" ON)
option(MEO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)

# Where the shared test data lives (read at run time, never copied).
set(MEO_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder with data/mocap")

if(MEO_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(src/core)
add_subdirectory(src/llm)
add_subdirectory(capi)
if(MEO_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(examples/c)
add_subdirectory(bench)
if(MEO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MEO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake)
