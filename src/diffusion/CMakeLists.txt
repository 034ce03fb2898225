# The diffusion infill (issue 4), as a module loaded on first use (issue 16, docs/ARCHITECTURE.md, "Modules").
# meo_diffusion_data: the dataset builder; needs only the core (the CLI links it without libtorch).
add_library(meo_diffusion_data STATIC dataset.cpp gap_sample.cpp overlay.cpp)
target_include_directories(meo_diffusion_data PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_diffusion_data PUBLIC meo_core PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_diffusion_data)

# The module's ABI string (MEO_MODULE_ABI_HASH: the top-level CMakeLists.txt). Only the two files
# that use it see the definition.
set(MEO_DIFFUSION_MODULE_ABI "meo-diffusion-module/2 meo-${PROJECT_VERSION} ${MEO_MODULE_ABI_HASH}")
set_source_files_properties(diffusion_module.cpp diffusion_module_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS "MEO_DIFFUSION_MODULE_ABI=\"${MEO_DIFFUSION_MODULE_ABI}\"")

# meo_diffusion_sidecar: the model sidecar (model_file.cpp) and its validation (sidecar.cpp);
# torch-free, so it is fuzzed (tests/fuzz/sidecar_fuzz.cpp) in a build without libtorch.
add_library(meo_diffusion_sidecar STATIC sidecar.cpp model_file.cpp)
target_include_directories(meo_diffusion_sidecar PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_diffusion_sidecar PUBLIC meo_core nlohmann_json::nlohmann_json)
meo_warnings(meo_diffusion_sidecar)

# meo_diffusion: the models (libtorch). Only these files of the project may include torch; they are
# linked into the module, the trainer, the benches and the diffusion tests, never into libmeo.
if(MEO_WITH_TORCH)
  add_library(meo_diffusion STATIC denoiser.cpp diffusion_infiller.cpp residual_inbetweener.cpp residual_infiller.cpp)
  target_link_libraries(meo_diffusion PUBLIC meo_diffusion_data nlohmann_json::nlohmann_json PRIVATE ${TORCH_LIBRARIES})
  # Where a model is found without configuration (default_model_dir): beside the library
  # (<libdir>/MEO_LIBDIR_TO_DATADIR/meo/models: "../share" for lib, "../../share" for
  # lib/x86_64-linux-gnu), the configured prefix, then the source tree.
  file(RELATIVE_PATH MEO_LIBDIR_TO_DATADIR "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_DATADIR}")
  target_link_libraries(meo_diffusion PUBLIC meo_diffusion_sidecar)
  target_compile_definitions(meo_diffusion PRIVATE
    MEO_LIBDIR_TO_DATADIR="${MEO_LIBDIR_TO_DATADIR}"
    MEO_INSTALLED_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/meo/models"
    MEO_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
  target_compile_definitions(meo_diffusion PUBLIC MEO_HAVE_TORCH=1)
  meo_warnings(meo_diffusion)

  # libmeo_diffusion.so: the module libmeo and the CLI load (diffusion_module.hpp).
  add_library(meo_diffusion_module MODULE diffusion_module.cpp)
  target_link_libraries(meo_diffusion_module PRIVATE meo_diffusion nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
  set_target_properties(meo_diffusion_module PROPERTIES
    OUTPUT_NAME meo_diffusion PREFIX lib
    LIBRARY_OUTPUT_DIRECTORY ${MEO_LIBRARY_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # It links the one core, libmeo.so; only its own static parts stay private to it.
  target_link_options(meo_diffusion_module PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:-Bsymbolic")
  meo_beside_core(meo_diffusion_module)
meo_warnings(meo_diffusion_module)
endif()

# meo_infill_choice: the infill by name ("auto", "diffusion", "spline"); loads the module, links no torch.
# Its objects are part of the core (cmake/Core.cmake); meo_infill_choice names it.
add_library(meo_infill_choice_objects OBJECT infiller_choice.cpp diffusion_module_loader.cpp)
target_link_libraries(meo_infill_choice_objects PUBLIC meo_core_headers)
if(MEO_WITH_TORCH)
  target_compile_definitions(meo_infill_choice_objects PRIVATE MEO_DIFFUSION_MODULE_BUILT=1)
endif()
meo_warnings(meo_infill_choice_objects)
add_library(meo_infill_choice INTERFACE)
target_link_libraries(meo_infill_choice INTERFACE meo_core)
