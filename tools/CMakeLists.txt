# The meo command line (docs/ARCHITECTURE.md, "The command line"). The program links libmeo.so (the
# core, which holds the rule translator) and the C++ runtime: the commands that need more live in CLI
# modules beside libmeo (../lib from bin/) and are loaded when they run:
# libmeo_cli_render.so (render: cairo), libmeo_cli_web.so (view, serve: the embedded viewer, zlib,
# cpp-httplib and OpenSSL) and libmeo_cli_chat.so (chat: libedit, and cairo for :render). A CLI
# module links the same libmeo.so and binds to the program's own code (meo_cli_common, whose
# objects the program links whole and exports), so one core runs in the process.
add_library(meo_cli_common STATIC cli_common.cpp session_setup.cpp)
target_include_directories(meo_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meo_cli_common PUBLIC meo_core meo_llm meo_infill_choice)
meo_warnings(meo_cli_common)

# The CLI modules' ABI: they bind to the program's symbols, so the tools' headers count as well.
meo_headers_hash(meo_cli_abi_hash "${MEO_MODULE_ABI_HASH}" ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(MEO_CLI_MODULE_ABI "meo-cli-module/1 meo-${PROJECT_VERSION} ${meo_cli_abi_hash}")

add_executable(meo_cli main.cpp cmd_info.cpp cmd_convert.cpp cmd_run.cpp cmd_query.cpp cmd_edit.cpp cmd_dataset.cpp
                       cmd_inbetween.cpp cmd_train.cpp cmd_doctor.cpp commands.cpp cli_modules.cpp heap_pages.cpp)
set_target_properties(meo_cli PROPERTIES OUTPUT_NAME meo RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                                         ENABLE_EXPORTS ON)
target_compile_definitions(meo_cli PRIVATE "MEO_CLI_MODULE_ABI=\"${MEO_CLI_MODULE_ABI}\"")
if(NOT MEO_CLI_BUILDS_MODULES)
  target_compile_definitions(meo_cli PRIVATE MEO_CLI_MODULES_ON_REQUEST)  # meo doctor's fix says so
endif()
target_link_libraries(meo_cli PRIVATE meo_cli_common meo_diffusion_data)
target_link_options(meo_cli PRIVATE "LINKER:--whole-archive" $<TARGET_FILE:meo_cli_common> "LINKER:--no-whole-archive")
# bin/meo finds libmeo.so in ../lib (the build tree) or the install's libdir, also once moved.
file(RELATIVE_PATH meo_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(meo_cli PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/${meo_bin_to_lib}")
meo_warnings(meo_cli)

# One CLI module: its sources, what it links, and the commands its entry point runs.
function(meo_cli_module name)
  cmake_parse_arguments(M "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_library(meo_cli_${name} MODULE cli_module_entry.cpp ${M_SOURCES})
  target_compile_definitions(meo_cli_${name} PRIVATE "MEO_CLI_MODULE_ABI=\"${MEO_CLI_MODULE_ABI}\"" ${M_DEFINES})
  # The core itself, and meo_cli_common's headers, not its code: that binds to the program's copy.
  target_link_libraries(meo_cli_${name} PRIVATE meo_core nlohmann_json::nlohmann_json ${M_LIBS})
  target_include_directories(meo_cli_${name} PRIVATE $<TARGET_PROPERTY:meo_cli_common,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(meo_cli_${name} PRIVATE $<TARGET_PROPERTY:meo_cli_common,INTERFACE_COMPILE_DEFINITIONS>)
  meo_beside_core(meo_cli_${name})
  set_target_properties(meo_cli_${name} PROPERTIES OUTPUT_NAME meo_cli_${name} PREFIX lib
                                                   LIBRARY_OUTPUT_DIRECTORY ${MEO_LIBRARY_OUTPUT_DIR})
  meo_warnings(meo_cli_${name})
  if(MEO_CLI_BUILDS_MODULES)
    add_dependencies(meo_cli meo_cli_${name})
  endif()
  install(TARGETS meo_cli_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

meo_cli_module(render SOURCES cmd_render.cpp render/filmstrip.cpp LIBS PkgConfig::CAIRO DEFINES MEO_CLI_RENDER)
set(meo_chat_libs PkgConfig::CAIRO)
set(meo_chat_defines MEO_CLI_CHAT)
if(LIBEDIT_FOUND)
  list(APPEND meo_chat_libs PkgConfig::LIBEDIT)
  list(APPEND meo_chat_defines MEO_HAVE_LIBEDIT)
endif()
meo_cli_module(chat SOURCES cmd_chat.cpp line_reader.cpp render/filmstrip.cpp LIBS ${meo_chat_libs}
               DEFINES ${meo_chat_defines})

# meo links neither libtorch nor libcurl: the diffusion infill and --llm load the modules beside
# libmeo (../lib from bin/) on first use; building meo builds them.
foreach(m meo_diffusion_module meo_llm_module meo_fbx_module)
  if(TARGET ${m} AND MEO_CLI_BUILDS_MODULES)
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
  set_target_properties(meo_train PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/${meo_bin_to_lib}")
  install(TARGETS meo_train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# meo view / meo serve (docs/WEB_EDITOR.md, "How the page is built"): three.js from node_modules/three
# and the viewer's files in view/ are embedded into a generated source at build time; without three
# the commands say so. esbuild (pinned in package.json) bundles the parts of three the viewer uses,
# minified and tree-shaken; without it the page carries three.js whole (about 2.2 MB, not 0.6 MB).
set(MEO_THREE_DIR "${PROJECT_SOURCE_DIR}/node_modules/three" CACHE PATH "three.js package bundled into meo view pages")
set(MEO_ESBUILD "${PROJECT_SOURCE_DIR}/node_modules/.bin/esbuild" CACHE FILEPATH "esbuild, which bundles three.js into meo view pages")
# The generated file's name says whether three.js and esbuild were there, so that configuring again
# after `npm ci` makes a new one (npm gives the package's files old times, so a dependency on them
# would not).
set(meo_view_args -DTHREE_DIR=${MEO_THREE_DIR} -DVIEW_DIR=${CMAKE_CURRENT_SOURCE_DIR}/view)
set(meo_view_depends view/embed_assets.cmake view/viewer.js view/viewer.css view/page.html)
# esbuild's launcher can exist without the platform binary it runs (an `npm ci --omit=optional`, a
# node_modules from another system): it must run, not only exist.
set(meo_esbuild_runs FALSE)
if(EXISTS "${MEO_ESBUILD}")
  execute_process(COMMAND "${MEO_ESBUILD}" --version RESULT_VARIABLE meo_esbuild_rc OUTPUT_QUIET ERROR_QUIET)
  if(meo_esbuild_rc EQUAL 0)
    set(meo_esbuild_runs TRUE)
  endif()
endif()
if(NOT EXISTS "${MEO_THREE_DIR}/build/three.core.js")
  message(WARNING "three.js not found at ${MEO_THREE_DIR} (npm ci): meo view and meo serve will refuse to run")
  set(meo_view_assets "${CMAKE_CURRENT_BINARY_DIR}/view_assets_without_three.cpp")
  target_compile_definitions(meo_cli PRIVATE MEO_HAVE_THREE=0 MEO_THREE_MINIFIED=0)
elseif(NOT meo_esbuild_runs)
  message(WARNING "esbuild not found, or it does not run, at ${MEO_ESBUILD} (npm ci): meo view pages carry three.js whole, unminified "
                  "(about 2.2 MB a page instead of 0.6 MB)")
  set(meo_view_assets "${CMAKE_CURRENT_BINARY_DIR}/view_assets_unminified.cpp")
  target_compile_definitions(meo_cli PRIVATE MEO_HAVE_THREE=1 MEO_THREE_MINIFIED=0)
else()
  set(meo_view_assets "${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp")
  target_compile_definitions(meo_cli PRIVATE MEO_HAVE_THREE=1 MEO_THREE_MINIFIED=1)
  set(three_min ${CMAKE_CURRENT_BINARY_DIR}/view_three.min.js)
  set(viewer_min ${CMAKE_CURRENT_BINARY_DIR}/view_viewer.min.js)
  add_custom_command(
    OUTPUT ${three_min} ${viewer_min}
    COMMAND ${MEO_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/view/three_entry.js --bundle --minify --format=iife
            --global-name=THREE --alias:three=${MEO_THREE_DIR} --log-level=warning --outfile=${three_min}
    COMMAND ${MEO_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/view/viewer.js --minify --log-level=warning
            --outfile=${viewer_min}
    DEPENDS view/three_entry.js view/viewer.js ${MEO_THREE_DIR}/package.json
    COMMENT "Bundling three.js and the viewer with esbuild")
  list(APPEND meo_view_args -DTHREE_BUNDLE=${three_min} -DVIEWER_JS=${viewer_min})
  list(APPEND meo_view_depends ${three_min} ${viewer_min})
endif()
add_custom_command(
  OUTPUT ${meo_view_assets}
  COMMAND ${CMAKE_COMMAND} ${meo_view_args} -DOUT=${meo_view_assets} -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  DEPENDS ${meo_view_depends}
  COMMENT "Embedding three.js and the viewer into meo")
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
set(meo_web_libs nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB)
set(meo_web_defines MEO_CLI_WEB)
pkg_check_modules(MEO_HTTPLIB IMPORTED_TARGET GLOBAL cpp-httplib)
if(MEO_HTTPLIB_FOUND)
  list(APPEND meo_web_libs PkgConfig::MEO_HTTPLIB)
else()
  message(WARNING "cpp-httplib not found (Debian: libcpp-httplib-dev): meo serve will refuse to run")
  list(APPEND meo_web_defines MEO_NO_HTTPLIB)
endif()
meo_cli_module(web SOURCES cmd_view.cpp cmd_serve.cpp view/page.cpp ${meo_view_assets} LIBS ${meo_web_libs}
               DEFINES ${meo_web_defines})
target_link_libraries(meo_cli PRIVATE nlohmann_json::nlohmann_json)
