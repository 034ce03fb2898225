# cmake --install: headers, libmeo.so, the meo::meo CMake package and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS meo EXPORT meoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The modules libmeo loads from its own folder (docs/ARCHITECTURE.md, "Modules").
foreach(m meo_diffusion_module meo_llm_module)
  if(TARGET ${m})
    install(TARGETS ${m} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endforeach()
install(FILES include/meo/meo.h include/meo/meo_common.h include/meo/meo_model.h include/meo/meo_motion.h include/meo/meo_session.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meo)
install(EXPORT meoTargets NAMESPACE meo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)

configure_package_config_file(cmake/meoConfig.cmake.in ${PROJECT_BINARY_DIR}/meoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meoConfig.cmake ${PROJECT_BINARY_DIR}/meoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)

configure_file(cmake/meo.pc.in ${PROJECT_BINARY_DIR}/meo.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/meo.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The shipped diffusion model, where libmeo looks for it once installed (default_model_dir).
if(TARGET meo_diffusion)
  file(GLOB MEO_MODEL_FILES ${PROJECT_SOURCE_DIR}/models/*.pt ${PROJECT_SOURCE_DIR}/models/*.json)
  if(MEO_MODEL_FILES)
    install(FILES ${MEO_MODEL_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/meo/models)
  endif()
endif()
