add_executable(meo_cli main.cpp cli_common.cpp cmd_info.cpp cmd_convert.cpp cmd_render.cpp cmd_run.cpp cmd_query.cpp cmd_edit.cpp cmd_chat.cpp cmd_dataset.cpp session_setup.cpp render/filmstrip.cpp)
set_target_properties(meo_cli PROPERTIES OUTPUT_NAME meo RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(meo_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meo_cli PRIVATE meo_core meo_llm meo_diffusion_data meo_infill_choice PkgConfig::CAIRO)
meo_warnings(meo_cli)
# meo links neither libtorch nor libcurl: the diffusion infill and --llm load the modules beside
# libmeo (../lib from bin/) on first use; building meo builds them.
foreach(m meo_diffusion_module meo_llm_module meo_fbx_module)
  if(TARGET ${m})
    add_dependencies(meo_cli ${m})
  endif()
endforeach()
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
