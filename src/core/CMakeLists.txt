add_library(meo_core STATIC
  math/rotation.cpp
  skeleton.cpp
  motion.cpp
  fk.cpp
  resample.cpp
  bvh/bvh_reader.cpp
  bvh/bvh_writer.cpp
  rig/canonical_body.cpp
  rig/rig_map.cpp
  rig/retarget.cpp
)
target_include_directories(meo_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_core)
