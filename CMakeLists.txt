cmake_minimum_required(VERSION 3.20)
project(meo VERSION 0.1.0 LANGUAGES C CXX)

option(MEO_WITH_TORCH "Build the diffusion infill layer (libtorch)" ON)
option(MEO_WITH_CURL "Build the LLM client layer (libcurl)" ON)
option(MEO_WITH_ASSIMP "Build the FBX reader module libmeo_fbx.so (Assimp)" ON)
option(MEO_BUILD_TESTS "Build the tests" ON)
option(MEO_BUILD_TOOLS "Build the meo command-line tool" ON)
# OFF: building meo (meo_cli) builds the program alone, and each module is its own target (the demo
# builds meo_cli and meo_cli_chat only: docs/BENCHMARKS.md, "The demo's own build").
option(MEO_CLI_BUILDS_MODULES "Building the meo program builds its modules too" ON)
option(MEO_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(MEO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
# The core inside libmeo.so, shared by its modules and the CLI (cmake/Core.cmake); a fuzzing build
# links it statically.
if(MEO_BUILD_FUZZERS)
  set(meo_core_shared_default OFF)
else()
  set(meo_core_shared_default ON)
endif()
option(MEO_CORE_SHARED "Build the core into libmeo.so, shared by its modules and the CLI" ${meo_core_shared_default})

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

# libmeo.so and its modules (libmeo_diffusion.so, libmeo_llm.so) in one folder: libmeo loads the
# modules from its own folder (docs/ARCHITECTURE.md, "Modules").
set(MEO_LIBRARY_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib)
# meo_beside_core(TARGET): a library in that folder finds libmeo.so beside itself, in the build
# tree and in a moved install (its RUNPATH is $ORIGIN).
function(meo_beside_core target)
  set_target_properties(${target} PROPERTIES BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
endfunction()
# The modules' ABI hash: the compiler and the public C++ headers whose types cross between libmeo
# and a module; a module from another build is refused (include/meo/core/module_loader.hpp).
# meo_headers_hash(OUT SEED GLOB): the MD5 of SEED and of every header GLOB matches, in sorted order.
function(meo_headers_hash out seed glob)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${glob})
  list(SORT headers)
  set(text "${seed}")
  foreach(h ${headers})
    file(MD5 ${h} md5)
    string(APPEND text ${md5})
  endforeach()
  string(MD5 hash "${text}")
  set(${out} ${hash} PARENT_SCOPE)
endfunction()
meo_headers_hash(MEO_MODULE_ABI_HASH "${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}"
                 ${PROJECT_SOURCE_DIR}/include/meo/*.hpp)
# The FBX module (src/fbx) and its loader in the core (src/core/io/fbx_reader.cpp) share this string.
set(MEO_FBX_MODULE_ABI "meo-fbx-module/2 meo-${PROJECT_VERSION} ${MEO_MODULE_ABI_HASH}")
set(MEO_LLM_MODULE_ABI "meo-llm-module/2 meo-${PROJECT_VERSION} ${MEO_MODULE_ABI_HASH}")
set(MEO_DIFFUSION_MODULE_ABI "meo-diffusion-module/2 meo-${PROJECT_VERSION} ${MEO_MODULE_ABI_HASH}")
# The three in one generated header (<meo_module_abi.h>, on meo_core_headers' include path): written
# only when a string changes, and every file that includes it is recompiled then.
configure_file(cmake/module_abi.h.in ${PROJECT_BINARY_DIR}/generated/meo_module_abi.h @ONLY)

add_subdirectory(src/core)
if(MEO_WITH_ASSIMP)
  add_subdirectory(src/fbx)
endif()
add_subdirectory(src/llm)
add_subdirectory(src/diffusion)
include(cmake/Core.cmake)
add_subdirectory(capi)
add_subdirectory(bindings/blender)
if(MEO_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(examples/c)
if(MEO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MEO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MEO_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Pch.cmake)
include(cmake/Install.cmake)
