add_library(meo_core STATIC
  log.cpp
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
  program/program.cpp
  program/vocabulary.cpp
  program/tokenizer.cpp
  program/parser.cpp
  program/validator.cpp
  program/printer.cpp
  program/program_json.cpp
  query/motion_query.cpp
  engine/pose_editor.cpp
  engine/anatomy.cpp
  engine/time_resolver.cpp
  engine/operators.cpp
  engine/constraints.cpp
  engine/spline_infiller.cpp
  engine/foot_cleanup.cpp
  engine/time_warp.cpp
  engine/edit_report.cpp
  engine/engine.cpp
  session/session.cpp
  metrics/metrics.cpp
  metrics/fidelity.cpp
)
target_include_directories(meo_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(meo_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
meo_warnings(meo_core)
