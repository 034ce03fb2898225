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
