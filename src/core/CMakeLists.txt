# The core's objects. They are linked into libmeo.so (cmake/Core.cmake), which the modules, the CLI
# and its modules link, so one copy of the core runs in a process (docs/ARCHITECTURE.md, "Modules").
# meo_core_headers: what compiling against the core needs.
add_library(meo_core_headers INTERFACE)
target_include_directories(meo_core_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(meo_core_headers INTERFACE Eigen3::Eigen)

add_library(meo_core_objects OBJECT
  log.cpp
  limits.cpp
  module_loader.cpp
  math/rotation.cpp
  skeleton.cpp
  motion_build.cpp
  motion.cpp
  fk.cpp
  resample.cpp
  io/file_output.cpp
  io/fbx_reader.cpp
  io/motion_file.cpp
  gltf/tinygltf_impl.cpp
  gltf/gltf_load.cpp
  gltf/gltf_accessor.cpp
  gltf/gltf_sampling.cpp
  gltf/gltf_reader.cpp
  gltf/gltf_writer.cpp
  gltf/gltf_template.cpp
  bvh/bvh_layout.cpp
  bvh/bvh_numbers.cpp
  bvh/bvh_reader.cpp
  bvh/bvh_writer.cpp
  rig/canonical_body.cpp
  rig/rig_map.cpp
  rig/retarget.cpp
  program/program.cpp
  program/vocabulary.cpp
  program/tokenizer.cpp
  program/parser.cpp
  program/validator.cpp
  program/typed_program.cpp
  program/printer.cpp
  program/program_json.cpp
  query/motion_query.cpp
  engine/pose_editor.cpp
  engine/anatomy.cpp
  engine/time_resolver.cpp
  engine/operators.cpp
  engine/jump.cpp
  engine/reach.cpp
  engine/constraints.cpp
  engine/spline_infiller.cpp
  engine/inbetween.cpp
  engine/foot_cleanup.cpp
  engine/stance.cpp
  engine/time_warp.cpp
  engine/edit_report.cpp
  engine/engine.cpp
  session/session.cpp
  metrics/metrics.cpp
  metrics/fidelity.cpp
  metrics/plausibility.cpp
  metrics/motion_features.cpp
  metrics/masked_gap.cpp
)
target_link_libraries(meo_core_objects PUBLIC meo_core_headers PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_core_objects)

# The FBX module's loader (docs/FORMATS.md, "FBX"): the ABI string it checks, and whether this
# build makes the module (else its message says Assimp was missing).
if(MEO_WITH_ASSIMP)
  set_source_files_properties(io/fbx_reader.cpp PROPERTIES COMPILE_DEFINITIONS MEO_FBX_MODULE_BUILT=1)
endif()
