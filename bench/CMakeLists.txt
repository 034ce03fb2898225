add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE meo_core)
target_compile_definitions(import_bench PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")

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
