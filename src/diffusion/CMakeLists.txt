# The diffusion infill (issue 4).
# meo_diffusion_data: the dataset builder; needs only the core (the CLI links it without libtorch).
add_library(meo_diffusion_data STATIC dataset.cpp)
target_include_directories(meo_diffusion_data PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_diffusion_data PUBLIC meo_core PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_diffusion_data)

# meo_diffusion_sidecar: the model sidecar (model_file.cpp) and its validation (sidecar.cpp);
# torch-free, so it is fuzzed (tests/fuzz/sidecar_fuzz.cpp) in a build without libtorch.
add_library(meo_diffusion_sidecar STATIC sidecar.cpp model_file.cpp)
target_include_directories(meo_diffusion_sidecar PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_diffusion_sidecar PUBLIC meo_core nlohmann_json::nlohmann_json)
meo_warnings(meo_diffusion_sidecar)

# meo_diffusion: the models (libtorch). Only these files of the project may include torch.
if(MEO_WITH_TORCH)
  add_library(meo_diffusion STATIC denoiser.cpp diffusion_infiller.cpp)
  target_link_libraries(meo_diffusion PUBLIC meo_diffusion_data nlohmann_json::nlohmann_json PRIVATE ${TORCH_LIBRARIES})
  target_link_libraries(meo_diffusion PUBLIC meo_diffusion_sidecar)
  # Where a model is found without configuration (default_model_dir): installed, then the source tree.
  target_compile_definitions(meo_diffusion PRIVATE
    MEO_INSTALLED_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/meo/models"
    MEO_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  target_compile_definitions(meo_diffusion PUBLIC MEO_HAVE_TORCH=1)
  meo_warnings(meo_diffusion)
endif()

# meo_infill_choice: the infill by name ("auto", "diffusion", "spline"), with or without libtorch.
add_library(meo_infill_choice STATIC infiller_choice.cpp)
target_include_directories(meo_infill_choice PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_infill_choice PUBLIC meo_core)
if(TARGET meo_diffusion)
  target_link_libraries(meo_infill_choice PUBLIC meo_diffusion)
endif()
meo_warnings(meo_infill_choice)
