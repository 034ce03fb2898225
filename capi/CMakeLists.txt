# libmeo.so: the C ABI and the core (cmake/Core.cmake). It exports the C functions (meo_*), the
# public ABI, and the core's C++ symbols (namespace meo) for meo's own modules and programs, which
# link it (docs/ARCHITECTURE.md, "Modules"). It links neither libtorch nor libcurl: the diffusion
# infill, the LLM client and the FBX reader are modules (libmeo_diffusion.so, libmeo_llm.so,
# libmeo_fbx.so) it loads on first use from its own folder; all are built into ${MEO_LIBRARY_OUTPUT_DIR}.
set(meo_capi_sources common.cpp motion.cpp load_options.cpp inbetween.cpp motion_arrays.cpp session.cpp model.cpp
                     limits.cpp self_location.cpp)
if(MEO_CORE_SHARED)
  add_library(meo SHARED ${meo_capi_sources} ${MEO_CORE_OBJECTS})
  target_link_libraries(meo PRIVATE meo_core_headers nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
  # What it exports (capi/exports.map), and calls inside it bind inside it, as when the core was
  # linked statically.
  target_link_options(meo PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map"
                                  "LINKER:-Bsymbolic-functions")
  set_target_properties(meo PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
else()
  add_library(meo SHARED ${meo_capi_sources})
  target_link_libraries(meo PRIVATE meo_core ${CMAKE_DL_LIBS})
endif()
target_include_directories(meo PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(meo PRIVATE MEO_BUILDING_LIBRARY)
# Where an installed libmeo finds the shipped model, relative to its own folder (a moved prefix works).
file(RELATIVE_PATH MEO_LIB_TO_MODEL_DIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/meo/models)
set_source_files_properties(model.cpp PROPERTIES COMPILE_DEFINITIONS "MEO_LIB_TO_MODEL_DIR=\"${MEO_LIB_TO_MODEL_DIR}\"")
set_target_properties(meo PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${MEO_LIBRARY_OUTPUT_DIR})
meo_beside_core(meo)
target_link_options(meo PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--as-needed")
# meo_modules: libmeo.so and the modules it loads, built together so they never come from different
# builds (the modules link libmeo.so, so libmeo cannot depend on them itself).
add_custom_target(meo_modules)
add_dependencies(meo_modules meo)
foreach(m meo_diffusion_module meo_llm_module meo_fbx_module)
  if(TARGET ${m})
    add_dependencies(meo_modules ${m})
  endif()
endforeach()
meo_warnings(meo)
