# libmeo_diffusion: the diffusion infill (issue 4). The dataset builder needs only the core; the
# models, trainer and sampler (libtorch) are the only code of the project that may include torch.
add_library(meo_diffusion STATIC
  dataset.cpp
)
target_include_directories(meo_diffusion PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_diffusion PUBLIC meo_core PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_diffusion)
