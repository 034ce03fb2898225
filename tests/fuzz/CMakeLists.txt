# Built only with -DMEO_BUILD_FUZZERS=ON and clang (scripts/test.sh does this in build-fuzz/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MEO_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
add_executable(bvh_fuzz bvh_fuzz.cpp)
target_compile_options(bvh_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
target_link_options(bvh_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(bvh_fuzz PRIVATE meo_core)
target_compile_options(meo_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
