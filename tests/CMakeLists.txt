find_package(GTest REQUIRED)

add_library(meo_test_support STATIC support/manifest.cpp support/clips.cpp support/gltf_forge.cpp)
target_link_libraries(meo_test_support PUBLIC meo_core nlohmann_json::nlohmann_json)
target_include_directories(meo_test_support PUBLIC support)
target_compile_definitions(meo_test_support PUBLIC MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")

# meo_add_test(name LABELS label... SOURCES file...)
function(meo_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES" ${ARGN})
  foreach(source IN LISTS T_SOURCES)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
      message(FATAL_ERROR "meo_add_test(${name}): no source file tests/${source}")
    endif()
  endforeach()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE meo_core meo_test_support GTest::gtest_main)
  meo_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
endfunction()

# Which tests cover each source file of src/ and capi/ without a test of its own name (<stem>_test.*):
# one line per file, "# covers PATH: TEST...", each TEST a ctest name registered in tests/ (checked by
# tests/docs/test_map_test.py, ctest test_map).
# covers capi/common.cpp: capi_test
# covers capi/limits.cpp: limits_capi_test
# covers capi/model.cpp: model_capi_test llm_capi_test
# covers capi/self_location.cpp: model_capi_test
# covers src/core/bvh/bvh_layout.cpp: gltf_hostile_test bvh_roundtrip_test
# covers src/core/bvh/bvh_writer.cpp: bvh_roundtrip_test bvh_reader_test
# covers src/core/engine/anatomy.cpp: anatomy_planes_test
# covers src/core/engine/constraints.cpp: engine_guarantees_test diffusion_infiller_test
# covers src/core/engine/edit_report.cpp: paraphrase_test session_capi_test
# covers src/core/engine/engine.cpp: engine_guarantees_test engine_combinations_test
# covers src/core/engine/foot_cleanup.cpp: engine_guarantees_test
# covers src/core/engine/operators.cpp: engine_guarantees_test reach_test
# covers src/core/engine/pose_editor.cpp: reach_test
# covers src/core/engine/time_resolver.cpp: occurrence_test
# covers src/core/engine/time_warp.cpp: engine_guarantees_test
# covers src/core/gltf/gltf_accessor.cpp: gltf_roundtrip_test gltf_hostile_test
# covers src/core/gltf/gltf_load.cpp: gltf_roundtrip_test gltf_hostile_test
# covers src/core/gltf/gltf_reader.cpp: gltf_roundtrip_test gltf_hostile_test
# covers src/core/gltf/gltf_sampling.cpp: gltf_roundtrip_test gltf_hostile_test
# covers src/core/gltf/gltf_writer.cpp: gltf_roundtrip_test gltf_template_test
# covers src/core/gltf/tinygltf_impl.cpp: gltf_roundtrip_test
# covers src/core/io/motion_file.cpp: gltf_roundtrip_test load_options_test
# covers src/core/limits.cpp: limits_env_test hostile_input_test
# covers src/core/log.cpp: limits_env_test
# covers src/core/metrics/fidelity.cpp: jump_test session_test engine_guarantees_test
# covers src/core/metrics/plausibility.cpp: engine_combinations_test
# covers src/core/module_loader.cpp: model_capi_missing_module model_capi_stale_module fbx_reader_test
# covers src/core/motion_build.cpp: motion_arrays_test
# covers src/core/program/parser.cpp: program_test typed_program_test
# covers src/core/program/printer.cpp: program_test
# covers src/core/program/program_json.cpp: program_test
# covers src/core/program/tokenizer.cpp: program_test
# covers src/core/program/validator.cpp: typed_program_test
# covers src/core/program/vocabulary.cpp: typed_program_test program_grammar_test
# covers src/core/resample.cpp: motion_test
# covers src/core/rig/canonical_body.cpp: retarget_test rig_map_test dataset_test
# covers src/core/skeleton.cpp: motion_test bvh_reader_test
# covers src/diffusion/diffusion_module.cpp: diffusion_infiller_test model_capi_test
# covers src/diffusion/diffusion_module_loader.cpp: diffusion_infiller_test model_capi_missing_module model_capi_stale_module
# covers src/diffusion/gap_sample.cpp: residual_inbetweener_test
# covers src/diffusion/infiller_choice.cpp: diffusion_infiller_test
# covers src/diffusion/overlay.cpp: diffusion_infiller_test residual_inbetweener_test
# covers src/diffusion/residual_infiller.cpp: residual_inbetweener_test
# covers src/diffusion/sidecar.cpp: model_file_test
# covers src/fbx/assimp_reader.cpp: fbx_reader_test fbx_hostile_test
# covers src/fbx/big_stack.cpp: fbx_hostile_test
# covers src/fbx/fbx_ascii_walk.cpp: fbx_hostile_test
# covers src/fbx/fbx_binary_walk.cpp: fbx_hostile_test
# covers src/fbx/fbx_module.cpp: fbx_reader_test fbx_hostile_test
# covers src/fbx/assimp_assert.cpp: fbx_hostile_test
# covers src/fbx/fbx_prescan.cpp: fbx_hostile_test fbx_reader_test
# covers src/llm/llm_module.cpp: llm_capi_test model_capi_test
# covers src/llm/llm_module_loader.cpp: model_capi_test model_capi_missing_module llm_capi_test
# covers src/llm/nlp/concepts.cpp: notes_reader_test
# covers src/llm/nlp/dl.cpp: notes_reader_test
# covers src/llm/nlp/hunspell_lib.cpp: notes_reader_test rule_translator_test
# covers src/llm/nlp/lexicon.cpp: notes_reader_test
# covers src/llm/nlp/link_grammar_lib.cpp: notes_reader_test
# covers src/llm/nlp/stemmer_lib.cpp: notes_reader_test
# covers src/llm/nlp/wordnet.cpp: notes_reader_test
# covers src/llm/notes_clauses.cpp: paraphrase_test
# covers src/llm/notes_conversation.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_describe.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_movements.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_duration.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_fallback.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_gaze.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_excess.cpp: paraphrase_test rule_translator_test
# covers src/llm/notes_extremes.cpp: notes_extremes_test paraphrase_test
# covers src/llm/notes_balance.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_carried.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_lessen.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_levels.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_nominal.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_path.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_reasons.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_stoop.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_tempo.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_undo.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_windup.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_negation.cpp: paraphrase_test rule_translator_test
# covers src/llm/notes_posture.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_parse.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_props.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_relations.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_verbs.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_refusal.cpp: notes_reader_test
# covers src/llm/notes_spans.cpp: notes_reader_test paraphrase_test
# covers src/llm/notes_spelling.cpp: notes_reader_test
# covers src/llm/notes_tokens.cpp: notes_reader_test
# covers src/llm/program_schema.cpp: reply_reader_test
# covers src/llm/prompt.cpp: notes_reader_test llm_translator_test
# covers src/llm/rule_actions.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_clauses.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_emit.cpp: rule_translator_test
# covers src/llm/rule_explain.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_followups.cpp: paraphrase_test rule_translator_test
# covers src/llm/rule_frames.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_history.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_motion_times.cpp: notes_reader_test paraphrase_test
# covers src/llm/rule_phases.cpp: rule_translator_test notes_reader_test
# covers src/llm/rule_phrase_tables.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_relations.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_rewrites.cpp: paraphrase_test rule_translator_test
# covers src/llm/rule_sides.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_text.cpp: rule_translator_test paraphrase_test
# covers src/llm/rule_words.cpp: notes_reader_test rule_translator_test

meo_add_test(rotation_test LABELS unit SOURCES core/math/rotation_test.cpp)
meo_add_test(motion_test LABELS unit SOURCES core/motion_test.cpp)
meo_add_test(bvh_reader_test LABELS unit SOURCES core/bvh/bvh_reader_test.cpp)
meo_add_test(bvh_roundtrip_test LABELS data SOURCES core/bvh/bvh_roundtrip_test.cpp)
meo_add_test(bvh_numbers_test LABELS unit SOURCES core/bvh/bvh_numbers_test.cpp)
meo_add_test(fk_test LABELS data SOURCES core/fk_test.cpp)
meo_add_test(rig_map_test LABELS unit SOURCES core/rig/rig_map_test.cpp)
meo_add_test(retarget_test LABELS data SOURCES core/rig/retarget_test.cpp)
if(TARGET rig_map_test)
  target_link_libraries(rig_map_test PRIVATE nlohmann_json::nlohmann_json)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/capi/CMakeLists.txt)
  add_subdirectory(capi)
endif()

add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${MEO_SHARED_DIR}/data/mocap/cmu-daz/standard.bvh)
set_tests_properties(install_consumer PROPERTIES LABELS "install"
                     PASS_REGULAR_EXPRESSION "both ran")

# scripts/setup.sh's profiles: the demo installs no test host, the test profile every one (docs/INSTALL.md).
add_test(NAME setup_profiles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_profiles_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(setup_profiles PROPERTIES LABELS "unit" PASS_REGULAR_EXPRESSION "setup profiles test: ok")
# No function over 80 lines in src/, capi/ and tools/ but the listed data tables (docs/ARCHITECTURE.md;
# Universal Ctags counts them; skipped without it).
add_test(NAME function_length COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/function_length_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(function_length PROPERTIES LABELS "unit" SKIP_RETURN_CODE 77)

# Python binding tests (Debian's interpreter sees python3-numpy and python3-pytest).
find_program(MEO_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# Libraries preloaded into these uninstrumented Python processes when libmeo is built with
# sanitizers (scripts/sanitize.sh sets it to libasan and libubsan). The interpreter itself leaks
# at exit and every stack in it has interpreter frames, so a suppression would hide libmeo's leaks
# too: leak checking is off here (capi_test and session_capi_test check the same C ABI for leaks).
set(MEO_TEST_PRELOAD "" CACHE STRING "LD_PRELOAD for the tests whose process loads libmeo from outside (sanitizer builds)")
if(MEO_TEST_PRELOAD)
  set(meo_preload ";LD_PRELOAD=${MEO_TEST_PRELOAD};ASAN_OPTIONS=halt_on_error=1:detect_leaks=0")
else()
  set(meo_preload "")
endif()
if(MEO_SYSTEM_PYTHON)
  add_test(NAME python_binding
           COMMAND ${MEO_SYSTEM_PYTHON} -m pytest -q ${PROJECT_SOURCE_DIR}/bindings/python/tests)
  set_tests_properties(python_binding PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python;MEO_LIBRARY=$<TARGET_FILE:meo>;MEO_MOCAP_DIR=${MEO_SHARED_DIR}/data/mocap;PYTHONDONTWRITEBYTECODE=1${meo_preload}")
  add_test(NAME example_python_session
           COMMAND ${MEO_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/edit_session.py
                   ${MEO_SHARED_DIR}/data/mocap/cmu-cc/002_01.bvh ${PROJECT_BINARY_DIR}/example_python_session)
  set_tests_properties(example_python_session PROPERTIES LABELS "example"
    PASS_REGULAR_EXPRESSION "no, the other hand.*1/1 checks passed"
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python;MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1${meo_preload}")
endif()

# The Blender add-on (bindings/blender) inside Blender on real clips; skipped (77) without Blender.
add_test(NAME blender_addon
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_addon_test.sh ${PROJECT_SOURCE_DIR} ${MEO_SHARED_DIR}/data/mocap)
set_tests_properties(blender_addon PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python;MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1")
# The add-on finds meo in a venv beside it, with no preference and no environment variable.
add_test(NAME blender_finder_venv
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_finder_venv_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(blender_finder_venv PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 120
  PASS_REGULAR_EXPRESSION "finder venv test: ok"
  ENVIRONMENT "MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1")
# The add-on zip (cmake --build build --target blender_addon_zip) installed by Blender runs an edit.
add_test(NAME blender_addon_zip
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_addon_zip_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE_DIR:meo> ${MEO_SHARED_DIR}/data/mocap)
set_tests_properties(blender_addon_zip PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 300
  PASS_REGULAR_EXPRESSION "addon zip test: ok" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# Write-back of only what an edit changed, on clips Blender's BVH importer reads (sparse Bezier, dense).
add_test(NAME blender_writeback
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_writeback_test.sh ${PROJECT_SOURCE_DIR} ${MEO_SHARED_DIR}/data/mocap)
set_tests_properties(blender_writeback PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 600
  PASS_REGULAR_EXPRESSION "writeback: all passed"
  ENVIRONMENT "MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1")

# The CLI on real data: info, convert (canonical, resampled), render.
if(TARGET meo_cli)
  # The paper's example programs run through meo run and render (pictures into the build tree).
  add_test(NAME paper_examples
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/paper_examples.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/paper_examples)
  set_tests_properties(paper_examples PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "paper examples: ok"
                       ENVIRONMENT "MEO_MOCAP_DIR=${MEO_SHARED_DIR}/data/mocap")
  add_test(NAME cli_smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_test.sh $<TARGET_FILE:meo_cli> ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(cli_smoke PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "cli test: ok")
  # meo links only the C++ runtime; render, view/serve and chat bring their libraries in CLI modules.
  add_test(NAME cli_link
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_link_test.sh $<TARGET_FILE:meo_cli> ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(cli_link PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "cli link test: ok")
  add_test(NAME cli_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_help_test.sh $<TARGET_FILE:meo_cli>)
  set_tests_properties(cli_help PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "cli help test: ok")
  # meo doctor: what it finds here, and what it says when a part is missing or broken (docs/INSTALL.md).
  add_test(NAME cli_doctor COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/doctor_test.sh $<TARGET_FILE:meo_cli>)
  set_tests_properties(cli_doctor PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "doctor test: ok" TIMEOUT 120)
  # Every shell and Python block of README.md, run on the shared data (tests/docs/readme_commands_test.py).
  add_test(NAME readme_commands
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands_test.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(readme_commands PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "readme commands: ok"
    TIMEOUT 900 ENVIRONMENT "MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME chat_tty
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/chat_tty_test.sh $<TARGET_FILE:meo_cli> ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(chat_tty PROPERTIES LABELS "cli" SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME cli_signal_cleanup
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/signal_cleanup_test.sh $<TARGET_FILE:meo_cli> ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(cli_signal_cleanup PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "signal cleanup test: ok"
                       TIMEOUT 300)
  # The second hardening round's glTF and FBX files through the CLI: exit, message, RSS, time, no output.
  add_executable(hostile_files tools/hostile_files.cpp)
  target_link_libraries(hostile_files PRIVATE meo_test_support)
  add_test(NAME cli_hostile_files
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/hostile_cli_test.py $<TARGET_FILE:meo_cli>
                   $<TARGET_FILE:hostile_files> ${MEO_SHARED_DIR}/data/mocap/cmu-cc/007_01.bvh)
  set_tests_properties(cli_hostile_files PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "hostile cli test: ok"
                       TIMEOUT 300)
endif()

# Every docs section the tree cites by name is a heading of that page (tests/docs/doc_refs_test.py).
add_test(NAME doc_refs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_refs_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_refs PROPERTIES LABELS "unit" PASS_REGULAR_EXPRESSION "doc refs: ok"
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# Every source file of src/ and capi/ has a test of its name or a "# covers" line above naming
# registered tests (tests/docs/test_map_test.py).
add_test(NAME test_map COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_map_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(test_map PROPERTIES LABELS "unit" PASS_REGULAR_EXPRESSION "test map: ok"
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The MEO engine.
meo_add_test(engine_combinations_test LABELS data SOURCES core/engine/engine_combinations_test.cpp)
meo_add_test(program_test LABELS unit SOURCES core/program/program_test.cpp)
meo_add_test(typed_program_test LABELS unit SOURCES core/program/typed_program_test.cpp)
meo_add_test(engine_guarantees_test LABELS data SOURCES core/engine/engine_guarantees_test.cpp)
meo_add_test(inbetween_test LABELS data SOURCES core/engine/inbetween_test.cpp)
meo_add_test(spline_infiller_test LABELS data SOURCES core/engine/spline_infiller_test.cpp)
meo_add_test(anatomy_planes_test LABELS data SOURCES core/engine/anatomy_planes_test.cpp)
meo_add_test(jump_test LABELS data SOURCES core/engine/jump_test.cpp)
meo_add_test(reach_test LABELS data SOURCES core/engine/reach_test.cpp)
meo_add_test(occurrence_test LABELS data SOURCES core/engine/occurrence_test.cpp)
meo_add_test(stance_test LABELS data SOURCES core/engine/stance_test.cpp)
if(TARGET jump_test)
  target_compile_definitions(jump_test PRIVATE MEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
meo_add_test(motion_query_test LABELS data SOURCES core/query/motion_query_test.cpp)
meo_add_test(session_test LABELS data SOURCES core/session/session_test.cpp)
meo_add_test(hostile_input_test LABELS data SOURCES core/hostile_input_test.cpp)
if(TARGET hostile_input_test)
  add_test(NAME hostile_input_env COMMAND hostile_input_test --gtest_filter=HostileEnv.*)
  set_tests_properties(hostile_input_env PROPERTIES LABELS "unit" ENVIRONMENT "MEO_LIMITS=frames=1234,bogus=7,joints=x")
endif()
meo_add_test(metrics_test LABELS data SOURCES core/metrics/metrics_test.cpp)

# The natural-language layer.
meo_add_test(rule_translator_test LABELS data SOURCES llm/rule_translator_test.cpp)
if(TARGET rule_translator_test)
  target_link_libraries(rule_translator_test PRIVATE meo_llm)
endif()
meo_add_test(reply_reader_test LABELS unit SOURCES llm/reply_reader_test.cpp)
if(TARGET reply_reader_test)
  target_link_libraries(reply_reader_test PRIVATE meo_llm nlohmann_json::nlohmann_json)
endif()
meo_add_test(program_grammar_test LABELS unit SOURCES llm/program_grammar_test.cpp)
if(TARGET program_grammar_test)
  target_link_libraries(program_grammar_test PRIVATE meo_llm nlohmann_json::nlohmann_json)
endif()
meo_add_test(notes_extremes_test LABELS data SOURCES llm/notes_extremes_test.cpp)
if(TARGET notes_extremes_test)
  target_link_libraries(notes_extremes_test PRIVATE meo_llm)
  target_include_directories(notes_extremes_test PRIVATE ${PROJECT_SOURCE_DIR}/src/llm)
endif()
meo_add_test(notes_reader_test LABELS data SOURCES llm/notes_reader_test.cpp)
if(TARGET notes_reader_test)
  # The notes reader's private headers (src/llm/nlp, notes_tokens.hpp): its libraries and stages.
  target_link_libraries(notes_reader_test PRIVATE meo_llm)
  target_include_directories(notes_reader_test PRIVATE ${PROJECT_SOURCE_DIR}/src/llm)
endif()
# The LLM settings of the C ABI and the CLI, read and checked in one place (its module part skips
# when the build has no libcurl).
meo_add_test(llm_settings_test LABELS unit SOURCES llm/llm_settings_test.cpp)
target_link_libraries(llm_settings_test PRIVATE meo_llm)
set_tests_properties(llm_settings_test PROPERTIES ENVIRONMENT "MEO_LLM_BASE_URL=;MEO_LLM_MODEL=;MEO_LLM_TEMPERATURE=")
meo_add_test(paraphrase_test LABELS data SOURCES llm/paraphrase_test.cpp)
if(TARGET paraphrase_test)
  target_link_libraries(paraphrase_test PRIVATE meo_llm)
  target_compile_definitions(paraphrase_test PRIVATE MEO_PARAPHRASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/llm/data")
endif()
if(TARGET meo_llm AND MEO_WITH_CURL)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
  if(HTTPLIB_FOUND)
    add_library(meo_test_llm_server STATIC support/scripted_llm_server.cpp)
    target_include_directories(meo_test_llm_server PUBLIC support)
    target_link_libraries(meo_test_llm_server PUBLIC PkgConfig::HTTPLIB PRIVATE nlohmann_json::nlohmann_json)
    meo_add_test(llm_translator_test LABELS unit SOURCES llm/llm_translator_test.cpp)
    target_link_libraries(llm_translator_test PRIVATE meo_llm_client meo_test_llm_server nlohmann_json::nlohmann_json)
    # The replay suite: reply shapes real models produce, and what the requests carry (issue 30).
    meo_add_test(llm_replay_test LABELS unit SOURCES llm/llm_replay_test.cpp)
    target_link_libraries(llm_replay_test PRIVATE meo_llm_client meo_test_llm_server nlohmann_json::nlohmann_json)
    meo_add_test(llm_request_test LABELS unit SOURCES llm/llm_request_test.cpp)
    target_link_libraries(llm_request_test PRIVATE meo_llm_client meo_test_llm_server nlohmann_json::nlohmann_json)
    meo_add_test(chat_client_test LABELS unit SOURCES llm/chat_client_test.cpp)
    target_link_libraries(chat_client_test PRIVATE meo_llm_client meo_test_llm_server)
    add_executable(llm_capi_test capi/llm_capi_test.cpp)
    target_link_libraries(llm_capi_test PRIVATE meo meo_test_support meo_test_llm_server nlohmann_json::nlohmann_json
                                                GTest::gtest_main)
    add_test(NAME llm_capi_test COMMAND llm_capi_test)
    set_tests_properties(llm_capi_test PROPERTIES LABELS "unit")
  else()
    message(WARNING "cpp-httplib not found: the loopback LLM tests are skipped")
  endif()
endif()
meo_add_test(motion_features_test LABELS data SOURCES core/metrics/motion_features_test.cpp)
meo_add_test(masked_gap_test LABELS data SOURCES core/metrics/masked_gap_test.cpp)

# The diffusion layer.
meo_add_test(dataset_test LABELS data SOURCES diffusion/dataset_test.cpp)
if(TARGET dataset_test)
  target_link_libraries(dataset_test PRIVATE meo_diffusion_data)
endif()
if(TARGET meo_diffusion)
  meo_add_test(denoiser_test LABELS data SOURCES diffusion/denoiser_test.cpp)
  if(TARGET denoiser_test)
    target_link_libraries(denoiser_test PRIVATE meo_diffusion)
  endif()
  meo_add_test(model_file_test LABELS data SOURCES diffusion/model_file_test.cpp)
  if(TARGET model_file_test)
    target_link_libraries(model_file_test PRIVATE meo_diffusion nlohmann_json::nlohmann_json)
  endif()
  meo_add_test(diffusion_infiller_test LABELS data SOURCES diffusion/diffusion_infiller_test.cpp)
  if(TARGET diffusion_infiller_test)
    target_link_libraries(diffusion_infiller_test PRIVATE meo_diffusion meo_infill_choice)
    target_compile_definitions(diffusion_infiller_test PRIVATE MEO_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
    add_dependencies(diffusion_infiller_test meo_diffusion_module)  # make_infiller loads it
  endif()
  meo_add_test(residual_inbetweener_test LABELS data SOURCES diffusion/residual_inbetweener_test.cpp)
  if(TARGET residual_inbetweener_test)
    target_link_libraries(residual_inbetweener_test PRIVATE meo_diffusion nlohmann_json::nlohmann_json)
  endif()
  meo_add_test(inbetween_learned_test LABELS data SOURCES diffusion/inbetween_learned_test.cpp)
  if(TARGET inbetween_learned_test)
    target_link_libraries(inbetween_learned_test PRIVATE meo_diffusion)
  endif()
endif()

# Safe file input and output (include/meo/core/io/file_output.hpp).
meo_add_test(file_output_test LABELS unit SOURCES core/io/file_output_test.cpp)

# The C# binding under Mono (bindings/csharp): built with mcs and run against this build's libmeo.
add_test(NAME csharp_binding
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/csharp/run_csharp_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/csharp $<TARGET_FILE_DIR:meo>)
set_tests_properties(csharp_binding PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MEO_MOCAP_DIR=${MEO_SHARED_DIR}/data/mocap")
# FBX through the module libmeo_fbx.so (docs/FORMATS.md, "FBX"): bad input without Blender,
# and files Blender writes read back within 1 mm (label host: runs blender; skips only without it).
if(TARGET meo_fbx_module)
  meo_add_test(fbx_reader_test LABELS unit SOURCES core/io/fbx_reader_test.cpp)
  if(TARGET fbx_reader_test)
    add_dependencies(fbx_reader_test meo_fbx_module)
    set_tests_properties(fbx_reader_test PROPERTIES ENVIRONMENT "MEO_MODULE_DIR=${MEO_LIBRARY_OUTPUT_DIR}")
  endif()
  meo_add_test(fbx_hostile_test LABELS unit SOURCES core/io/fbx_hostile_test.cpp)
  if(TARGET fbx_hostile_test)
    add_dependencies(fbx_hostile_test meo_fbx_module)
    set_tests_properties(fbx_hostile_test PROPERTIES ENVIRONMENT "MEO_MODULE_DIR=${MEO_LIBRARY_OUTPUT_DIR}")
  endif()
  add_executable(fbx_blender_test core/io/fbx_blender_test.cpp)
  target_link_libraries(fbx_blender_test PRIVATE meo_core meo_test_support nlohmann_json::nlohmann_json)
  add_dependencies(fbx_blender_test meo_fbx_module)
  meo_warnings(fbx_blender_test)
  add_test(NAME fbx_blender_test
           COMMAND fbx_blender_test ${PROJECT_SOURCE_DIR}/tests/blender/fbx_export.py ${PROJECT_BINARY_DIR}/fbx_blender_test)
  set_tests_properties(fbx_blender_test PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 900
                       ENVIRONMENT "MEO_MODULE_DIR=${MEO_LIBRARY_OUTPUT_DIR}")
endif()
# meo view / meo serve in headless Chromium (tests/view/*.mjs, docs/WEB_EDITOR.md). They skip (77)
# only when node or Chromium is absent; the pictures they take land in the build folder.
if(TARGET meo_cli)
  find_program(MEO_NODE node)
  set(meo_browser_tests view_page gpu_restart)
  if(TARGET PkgConfig::MEO_HTTPLIB)
    list(APPEND meo_browser_tests editor serve_glb serve_seek)  # meo serve needs cpp-httplib
    # meo serve under 16 slow and 16 idle clients, the per-address cap, and 60 edits within a 48 MiB
    # session budget (docs/LIMITS.md, "meo serve").
    add_test(NAME serve_guard_test
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/serve_test.py $<TARGET_FILE:meo_cli>
                     ${MEO_SHARED_DIR}/data/mocap/cmu-cc/007_01.bvh --edits 60 --budget 50331648)
    set_tests_properties(serve_guard_test PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "serve test: ok"
                         TIMEOUT 300)
    # An edit from motion_0 after two edits: the same bytes through the Python package and meo serve,
    # and no front end rewrites program text to branch (docs/HOSTS.md, "Branching").
    if(MEO_SYSTEM_PYTHON)
      add_test(NAME branch_bytes_test
               COMMAND ${MEO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/branch_bytes_test.py $<TARGET_FILE:meo_cli>
                       ${PROJECT_SOURCE_DIR} ${MEO_SHARED_DIR}/data/mocap/cmu-cc/007_01.bvh)
      set_tests_properties(branch_bytes_test PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "branch bytes test: ok"
        ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python;MEO_LIBRARY=$<TARGET_FILE:meo>;PYTHONDONTWRITEBYTECODE=1${meo_preload}")
    endif()
  endif()
  foreach(t ${meo_browser_tests})
    if(MEO_NODE)
      add_test(NAME ${t}_browser_test
               COMMAND ${MEO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view/${t}_test.mjs $<TARGET_FILE:meo_cli>
                       ${MEO_SHARED_DIR}/data/mocap/cmu-cc/007_01.bvh ${CMAKE_CURRENT_BINARY_DIR})
    else()
      add_test(NAME ${t}_browser_test COMMAND sh -c "echo 'node not found: skipped'; exit 77")
    endif()
    set_tests_properties(${t}_browser_test PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
# glTF 2.0 in and out, the format following the extension (docs/FORMATS.md, "By extension").
meo_add_test(gltf_roundtrip_test LABELS data SOURCES core/gltf/gltf_roundtrip_test.cpp)
meo_add_test(gltf_hostile_test LABELS unit SOURCES core/gltf/gltf_hostile_test.cpp)
meo_add_test(gltf_template_test LABELS data SOURCES core/gltf/gltf_template_test.cpp)
meo_add_test(limits_env_test LABELS unit SOURCES core/limits_env_test.cpp)
if(TARGET limits_env_test)
  set_tests_properties(limits_env_test PROPERTIES ENVIRONMENT "MEO_LIMITS=frames=abc,joints=5000" TIMEOUT 60)
endif()
if(TARGET gltf_roundtrip_test)
  target_link_libraries(gltf_roundtrip_test PRIVATE nlohmann_json::nlohmann_json)
endif()
if(TARGET gltf_template_test)
  target_link_libraries(gltf_template_test PRIVATE nlohmann_json::nlohmann_json)
endif()
# Host programs on meo's glTF output: the Khronos validator (node) and Blender's importer.
if(TARGET meo_cli)
  set(MEO_NODE_MODULES "${PROJECT_SOURCE_DIR}/node_modules" CACHE PATH "node_modules holding gltf-validator")
  add_test(NAME gltf_validator
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/gltf_validator_test.sh $<TARGET_FILE:meo_cli>
                   ${MEO_SHARED_DIR}/data/mocap ${MEO_NODE_MODULES})
  set_tests_properties(gltf_validator PROPERTIES LABELS "host" SKIP_RETURN_CODE 77
                       PASS_REGULAR_EXPRESSION "gltf validator: ok")
  add_test(NAME gltf_template_host
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/gltf_template_test.sh $<TARGET_FILE:meo_cli>
                   ${MEO_SHARED_DIR}/data/mocap ${MEO_NODE_MODULES})
  set_tests_properties(gltf_template_host PROPERTIES LABELS "host" SKIP_RETURN_CODE 77 TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "gltf template test: ok")
endif()
add_executable(gltf_fk_dump host/gltf_fk_dump.cpp)
target_link_libraries(gltf_fk_dump PRIVATE meo_core nlohmann_json::nlohmann_json)
add_test(NAME blender_gltf_import
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/blender_gltf_test.sh $<TARGET_FILE:gltf_fk_dump>
                 ${MEO_SHARED_DIR}/data/mocap ${PROJECT_SOURCE_DIR})
set_tests_properties(blender_gltf_import PROPERTIES LABELS "host" SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION "blender gltf import: ok")
if(TARGET meo_cli)
  add_test(NAME cli_gltf COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli_gltf_test.sh $<TARGET_FILE:meo_cli>
                                 ${MEO_SHARED_DIR}/data/mocap)
  set_tests_properties(cli_gltf PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "cli gltf test: ok")
endif()
