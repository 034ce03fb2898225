add_executable(meo_cli main.cpp cli_common.cpp cmd_info.cpp cmd_convert.cpp cmd_render.cpp cmd_run.cpp cmd_query.cpp cmd_edit.cpp cmd_chat.cpp cmd_dataset.cpp cmd_inbetween.cpp cmd_train.cpp commands.cpp line_reader.cpp session_setup.cpp render/filmstrip.cpp)
set_target_properties(meo_cli PROPERTIES OUTPUT_NAME meo RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(meo_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meo_cli PRIVATE meo_core meo_llm meo_diffusion_data meo_infill_choice PkgConfig::CAIRO)
meo_warnings(meo_cli)
if(LIBEDIT_FOUND)
  target_link_libraries(meo_cli PRIVATE PkgConfig::LIBEDIT)
  target_compile_definitions(meo_cli PRIVATE MEO_HAVE_LIBEDIT)
endif()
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
  add_executable(meo_train train_main.cpp train_inbetween.cpp cli_common.cpp)
  set_target_properties(meo_train PROPERTIES OUTPUT_NAME meo-train RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_include_directories(meo_train PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(meo_train PRIVATE meo_core meo_diffusion nlohmann_json::nlohmann_json)
  target_compile_definitions(meo_train PRIVATE MEO_MOCAP_DIR="${MEO_SHARED_DIR}/data/mocap")
  meo_warnings(meo_train)
  install(TARGETS meo_train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# meo view / meo serve (docs/WEB_EDITOR.md): three.js from node_modules/three and the viewer's files in
# view/ are embedded into a generated source at build time; without three the commands say so.
set(MEO_THREE_DIR "${PROJECT_SOURCE_DIR}/node_modules/three" CACHE PATH "three.js package bundled into meo view pages")
# The generated file's name says whether three.js was there, so that configuring again after
# `npm ci` makes a new one (npm gives the package's files old times, so a dependency on them would
# not).
if(NOT EXISTS "${MEO_THREE_DIR}/build/three.core.js")
  message(WARNING "three.js not found at ${MEO_THREE_DIR} (npm ci): meo view and meo serve will refuse to run")
  set(meo_view_assets "${CMAKE_CURRENT_BINARY_DIR}/view_assets_without_three.cpp")
else()
  set(meo_view_assets "${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp")
endif()
add_custom_command(
  OUTPUT ${meo_view_assets}
  COMMAND ${CMAKE_COMMAND} -DTHREE_DIR=${MEO_THREE_DIR} -DVIEW_DIR=${CMAKE_CURRENT_SOURCE_DIR}/view
          -DOUT=${meo_view_assets} -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  DEPENDS view/embed_assets.cmake view/viewer.js view/viewer.css view/page.html
  COMMENT "Embedding three.js and the viewer into meo")
target_sources(meo_cli PRIVATE cmd_view.cpp cmd_serve.cpp view/page.cpp ${meo_view_assets})
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(meo_cli PRIVATE nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB)
pkg_check_modules(MEO_HTTPLIB IMPORTED_TARGET GLOBAL cpp-httplib)
if(MEO_HTTPLIB_FOUND)
  target_link_libraries(meo_cli PRIVATE PkgConfig::MEO_HTTPLIB)
else()
  message(WARNING "cpp-httplib not found (Debian: libcpp-httplib-dev): meo serve will refuse to run")
  target_compile_definitions(meo_cli PRIVATE MEO_NO_HTTPLIB)
endif()
