add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE meo_core)
target_compile_definitions(import_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")

add_executable(plausibility_bench plausibility_bench.cpp)
target_link_libraries(plausibility_bench PRIVATE meo_core)
add_executable(edit_bench edit_bench.cpp)
target_link_libraries(edit_bench PRIVATE meo_core)
target_compile_definitions(edit_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")

if(TARGET meo_diffusion)
  add_executable(diffusion_bench diffusion_bench.cpp fid_bootstrap.cpp)
  target_link_libraries(diffusion_bench PRIVATE meo_core meo_diffusion)
  target_compile_definitions(diffusion_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")
endif()

if(TARGET meo_diffusion)
  add_executable(denoiser_probe denoiser_probe.cpp)
  target_link_libraries(denoiser_probe PRIVATE meo_diffusion)
endif()

# load_bench: ldd count, dlopen + meo_version(), a whole-process spline edit and its RSS, the first
# learned edit against a bare dlopen of libtorch (issue 16; docs/BENCHMARKS.md). A program, not a ctest.
if(TARGET meo AND TARGET meo_cli)
  add_executable(load_bench load_bench.c proc_timing.c)
  target_link_libraries(load_bench PRIVATE ${CMAKE_DL_LIBS})
  set(MEO_BENCH_TORCH_LIBRARY "${TORCH_LIBRARY}")
  if(NOT MEO_BENCH_TORCH_LIBRARY)
    set(MEO_BENCH_TORCH_LIBRARY "libtorch.so")
  endif()
  target_compile_definitions(load_bench PRIVATE MEO_BENCH_LIB="$<TARGET_FILE:meo>" MEO_BENCH_CLI="$<TARGET_FILE:meo_cli>"
                             MEO_BENCH_TORCH="${MEO_BENCH_TORCH_LIBRARY}" MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")
  add_dependencies(load_bench meo meo_cli)
endif()

# startup_bench: whole commands (meo --version, info, convert, edit; Python; the C ABI) as ratios to an
# empty C program started in the same run (docs/BENCHMARKS.md, "Start-up and whole commands").
if(TARGET meo AND TARGET meo_cli)
  add_executable(startup_empty empty_program.c)
  add_executable(startup_bench startup_bench.c proc_timing.c)
  target_link_libraries(startup_bench PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(startup_bench PRIVATE MEO_BENCH_LIB="$<TARGET_FILE:meo>" MEO_BENCH_CLI="$<TARGET_FILE:meo_cli>"
                             MEO_BENCH_EMPTY="$<TARGET_FILE:startup_empty>"
                             MEO_BENCH_PYTHONPATH="${PROJECT_SOURCE_DIR}/bindings/python"
                             MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")
  add_dependencies(startup_bench meo meo_cli startup_empty)
endif()

# In-betweening: gaps of 0.5-3 s with the truth known, every infill and two baselines (issue 15).
if(TARGET meo_diffusion)
  add_executable(inbetween_bench inbetween_bench.cpp)
  target_link_libraries(inbetween_bench PRIVATE meo_core meo_diffusion)
  target_compile_definitions(inbetween_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")
endif()

# The notes reader's translation time per note (docs/BENCHMARKS.md, "Notes reader").
add_executable(notes_bench notes_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/clips.cpp
                           ${PROJECT_SOURCE_DIR}/tests/support/manifest.cpp)
target_include_directories(notes_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(notes_bench PRIVATE meo_llm nlohmann_json::nlohmann_json)
target_compile_definitions(notes_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap"
                                               MEO_PARAPHRASE_DIR="${PROJECT_SOURCE_DIR}/tests/llm/data")
