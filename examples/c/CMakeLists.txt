add_executable(example_c_summary summary.c)
target_link_libraries(example_c_summary PRIVATE meo)
set_target_properties(example_c_summary PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(example_c_summary PRIVATE -Wall -Wextra -pedantic -Werror)
if(MEO_BUILD_TESTS)
  add_test(NAME example_c_summary
           COMMAND example_c_summary ${MEO_SHARED_DIR}/data/mocap/cmu-daz/martial/03.bvh)
  set_tests_properties(example_c_summary PROPERTIES LABELS "example"
                       PASS_REGULAR_EXPRESSION "rig: daz;.*left_wrist")
endif()

add_executable(example_c_edit edit.c)
target_link_libraries(example_c_edit PRIVATE meo)
set_target_properties(example_c_edit PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(example_c_edit PRIVATE -Wall -Wextra -pedantic -Werror)
if(MEO_BUILD_TESTS)
  add_test(NAME example_c_edit
           COMMAND example_c_edit ${MEO_SHARED_DIR}/data/mocap/cmu-daz/martial/04.bvh ${PROJECT_BINARY_DIR}/example_edit.bvh)
  set_tests_properties(example_c_edit PROPERTIES LABELS "example"
                       PASS_REGULAR_EXPRESSION "\"passed\": true.*wrote .*example_edit.bvh")
endif()

add_executable(example_c_in_memory in_memory.c)
target_link_libraries(example_c_in_memory PRIVATE meo m)
set_target_properties(example_c_in_memory PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(example_c_in_memory PRIVATE -Wall -Wextra -pedantic -Werror)
if(MEO_BUILD_TESTS)
  add_test(NAME example_c_in_memory
           COMMAND example_c_in_memory ${MEO_SHARED_DIR}/data/mocap/cmu-cc/007_01.bvh)
  set_tests_properties(example_c_in_memory PROPERTIES LABELS "example"
                       PASS_REGULAR_EXPRESSION "in_memory: PASSED")
endif()
