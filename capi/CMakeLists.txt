# libmeo.so: the C ABI. It links neither libtorch nor libcurl: the diffusion infill and the LLM
# client are modules (libmeo_diffusion.so, libmeo_llm.so) it loads on first use from its own
# folder (docs/ARCHITECTURE.md, "Modules"); all three are built into ${MEO_LIBRARY_OUTPUT_DIR}.
add_library(meo SHARED common.cpp motion.cpp load_options.cpp inbetween.cpp motion_arrays.cpp session.cpp model.cpp limits.cpp self_location.cpp)
target_link_libraries(meo PRIVATE meo_core meo_llm meo_infill_choice ${CMAKE_DL_LIBS})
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
# Keep the static core's symbols out of the dynamic symbol table.
target_link_options(meo PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--as-needed")
# Building libmeo builds the modules it loads, so the three never come from different builds.
foreach(m meo_diffusion_module meo_llm_module meo_fbx_module)
  if(TARGET ${m})
    add_dependencies(meo ${m})
  endif()
endforeach()
meo_warnings(meo)
