add_executable(capi_test capi_test.cpp)
target_link_libraries(capi_test PRIVATE meo meo_test_support GTest::gtest_main)
add_test(NAME capi_test COMMAND capi_test)
set_tests_properties(capi_test PROPERTIES LABELS "unit")

# The public headers compile as strict C.
add_executable(capi_strict_c strict_c_headers.c)
target_include_directories(capi_strict_c PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(capi_strict_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_strict_c PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
add_test(NAME capi_strict_c COMMAND capi_strict_c)
set_tests_properties(capi_strict_c PROPERTIES LABELS "unit")

add_executable(session_capi_test session_capi_test.cpp)
target_link_libraries(session_capi_test PRIVATE meo meo_test_support GTest::gtest_main)
add_test(NAME session_capi_test COMMAND session_capi_test)
set_tests_properties(session_capi_test PROPERTIES LABELS "data")
if(TARGET meo_diffusion)
  target_compile_definitions(session_capi_test PRIVATE MEO_TEST_HAVE_TORCH=1)
endif()

add_executable(limits_capi_test limits_capi_test.cpp)
target_link_libraries(limits_capi_test PRIVATE meo GTest::gtest_main)
add_test(NAME limits_capi_test COMMAND limits_capi_test)
set_tests_properties(limits_capi_test PROPERTIES LABELS "unit")
add_executable(motion_arrays_test motion_arrays_test.cpp)
target_link_libraries(motion_arrays_test PRIVATE meo meo_test_support GTest::gtest_main)
add_test(NAME motion_arrays_test COMMAND motion_arrays_test)
set_tests_properties(motion_arrays_test PROPERTIES LABELS "data")
# Model and translator handles (issue 16): a model shared by sessions on 4 threads, loads from a
# folder and from memory, translators, option versions; then the same binary with the modules
# missing, and with a stale module, in their own processes.
find_package(Threads REQUIRED)
add_executable(model_capi_test model_capi_test.cpp)
target_link_libraries(model_capi_test PRIVATE meo meo_test_support GTest::gtest_main Threads::Threads)
target_compile_definitions(model_capi_test PRIVATE MEO_TEST_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
add_test(NAME model_capi_test COMMAND model_capi_test)
set_tests_properties(model_capi_test PROPERTIES LABELS "data")
add_test(NAME model_capi_missing_module COMMAND model_capi_test)
set_tests_properties(model_capi_missing_module PROPERTIES LABELS "data"
  ENVIRONMENT "MEO_MODULE_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_modules;MEO_TEST_MISSING_MODULE=not found")
add_library(meo_stale_module MODULE stale_module.cpp)
set_target_properties(meo_stale_module PROPERTIES OUTPUT_NAME meo_diffusion PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stale_module)
add_dependencies(model_capi_test meo_stale_module)
add_test(NAME model_capi_stale_module COMMAND model_capi_test)
set_tests_properties(model_capi_stale_module PROPERTIES LABELS "data"
  ENVIRONMENT "MEO_MODULE_DIR=${CMAKE_CURRENT_BINARY_DIR}/stale_module;MEO_TEST_MISSING_MODULE=stale")

# meo_motion_inbetween: frames outside the gap and keys exact, errors (include/meo/meo_inbetween.h).
add_executable(inbetween_capi_test inbetween_capi_test.cpp)
target_link_libraries(inbetween_capi_test PRIVATE meo meo_test_support GTest::gtest_main)
add_test(NAME inbetween_capi_test COMMAND inbetween_capi_test)
set_tests_properties(inbetween_capi_test PROPERTIES LABELS "data")

# Load options version 2 (animation, skin, sample_fps; version 1 structs) and glTF/GLB from memory
# (include/meo/meo_motion.h); the two-animation GLB is made with tinygltf from two real clips.
# It writes GLBs with tinygltf, whose code libmeo.so keeps to itself: its own copy of the implementation.
add_executable(load_options_test load_options_test.cpp ${PROJECT_SOURCE_DIR}/src/core/gltf/tinygltf_impl.cpp)
target_link_libraries(load_options_test PRIVATE meo meo_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
add_test(NAME load_options_test COMMAND load_options_test)
set_tests_properties(load_options_test PROPERTIES LABELS "data")

# The learned-infill module's log lines reach a C host's log callback (one core, one log sink).
if(TARGET meo_diffusion_module)
  add_executable(module_log_capi_test module_log_capi_test.c)
  target_link_libraries(module_log_capi_test PRIVATE meo)
  set_target_properties(module_log_capi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  add_test(NAME module_log_capi_test COMMAND module_log_capi_test ${MEO_SHARED_DIR}/data/mocap/cmu-cc/002_01.bvh)
  set_tests_properties(module_log_capi_test PROPERTIES LABELS "data" SKIP_RETURN_CODE 77)
endif()
