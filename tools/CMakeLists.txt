add_executable(meo_cli main.cpp cli_common.cpp cmd_info.cpp cmd_convert.cpp cmd_render.cpp cmd_run.cpp cmd_query.cpp cmd_edit.cpp cmd_chat.cpp cmd_dataset.cpp session_setup.cpp render/filmstrip.cpp)
set_target_properties(meo_cli PROPERTIES OUTPUT_NAME meo RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(meo_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meo_cli PRIVATE meo_core meo_llm meo_diffusion_data PkgConfig::CAIRO)
if(TARGET meo_diffusion)
  target_link_libraries(meo_cli PRIVATE meo_diffusion)  # the default infill
endif()
meo_warnings(meo_cli)
install(TARGETS meo_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# meo-train links libtorch, so it is its own program; `meo train` runs it.
if(TARGET meo_diffusion)
  add_executable(meo_train train_main.cpp cli_common.cpp)
  set_target_properties(meo_train PROPERTIES OUTPUT_NAME meo-train RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_include_directories(meo_train PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(meo_train PRIVATE meo_core meo_diffusion nlohmann_json::nlohmann_json)
  meo_warnings(meo_train)
  install(TARGETS meo_train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
