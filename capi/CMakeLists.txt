add_library(meo SHARED common.cpp motion.cpp motion_arrays.cpp session.cpp)
target_link_libraries(meo PRIVATE meo_core meo_llm meo_infill_choice)
target_include_directories(meo PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(meo PRIVATE MEO_BUILDING_LIBRARY)
set_target_properties(meo PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# Keep the static core's symbols out of the dynamic symbol table.
target_link_options(meo PRIVATE "LINKER:--exclude-libs,ALL")
meo_warnings(meo)
