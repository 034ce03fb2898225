# cmake --install: headers, libmeo.so, the meo::meo CMake package and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS meo EXPORT meoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# A fuzzing build's static core, which libmeo links (cmake/Core.cmake).
if(NOT MEO_CORE_SHARED)
  install(TARGETS meo_core EXPORT meoTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
# The modules libmeo loads from its own folder (docs/ARCHITECTURE.md, "Modules").
foreach(m meo_diffusion_module meo_llm_module meo_fbx_module)
  if(TARGET ${m})
    install(TARGETS ${m} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endforeach()
install(FILES include/meo/meo.h include/meo/meo_common.h include/meo/meo_inbetween.h include/meo/meo_limits.h include/meo/meo_model.h include/meo/meo_motion.h include/meo/meo_session.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meo)
install(EXPORT meoTargets NAMESPACE meo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)

configure_package_config_file(cmake/meoConfig.cmake.in ${PROJECT_BINARY_DIR}/meoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meoConfig.cmake ${PROJECT_BINARY_DIR}/meoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meo)

# meo.pc finds the prefix from its own folder (${pcfiledir}: <prefix>/<libdir>/pkgconfig), so a
# moved install still works: "../.." for lib, "../../.." for lib/x86_64-linux-gnu. An absolute
# libdir or includedir is kept as configured (that install cannot move).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(MEO_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(MEO_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(MEO_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH MEO_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" MEO_PC_UP "${MEO_PC_UP}")
  set(MEO_PC_PREFIX "\${pcfiledir}/${MEO_PC_UP}")
  set(MEO_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(MEO_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(cmake/meo.pc.in ${PROJECT_BINARY_DIR}/meo.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/meo.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The shipped diffusion model, where libmeo looks for it once installed (default_model_dir).
if(TARGET meo_diffusion)
  file(GLOB MEO_MODEL_FILES ${PROJECT_SOURCE_DIR}/models/*.pt ${PROJECT_SOURCE_DIR}/models/*.json)
  if(MEO_MODEL_FILES)
    install(FILES ${MEO_MODEL_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/meo/models)
  endif()
endif()

# The documentation, laid out as in the repository so README.md's links work:
# <prefix>/share/doc/meo/README.md and share/doc/meo/docs/ (the pages and their pictures).
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
