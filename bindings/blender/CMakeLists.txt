# The Blender add-on as one zip with meo inside it (bindings/blender/make_addon_zip.py):
#   cmake --build build --target blender_addon_zip   ->  build/meo_blender.zip
find_program(MEO_ZIP_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MEO_ZIP_PYTHON)
  set(meo_zip_deps meo)
  foreach(t meo_fbx_module meo_llm_module meo_diffusion_module)
    if(TARGET ${t})
      list(APPEND meo_zip_deps ${t})
    endif()
  endforeach()
  add_custom_target(blender_addon_zip
    COMMAND ${MEO_ZIP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_addon_zip.py ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE_DIR:meo> ${PROJECT_BINARY_DIR}/meo_blender.zip
    DEPENDS ${meo_zip_deps}
    COMMENT "the Blender add-on zip with meo inside it"
    VERBATIM)
endif()
