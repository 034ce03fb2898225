# libmeo_fbx.so: FBX reading through Assimp, the only code that includes Assimp; libmeo and the CLI
# load it on first use (meo/core/io/fbx_module.hpp; docs/FORMATS.md, "FBX";
# docs/ARCHITECTURE.md, "Modules").
# The pre-scan (fbx_prescan.cpp and the two walkers) and the big-stack thread guard Assimp
# (docs/LIMITS.md, "FBX files").
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # the pre-scan inflates animation curves' values
add_library(meo_fbx_reader STATIC assimp_reader.cpp big_stack.cpp fbx_prescan.cpp fbx_binary_walk.cpp
                                  fbx_ascii_walk.cpp)
target_link_libraries(meo_fbx_reader PUBLIC meo_core PRIVATE assimp::assimp Threads::Threads ZLIB::ZLIB)
meo_warnings(meo_fbx_reader)

# assimp_assert.cpp is the module's own source, not the static library's, so that it is exported.
add_library(meo_fbx_module MODULE fbx_module.cpp assimp_assert.cpp)
target_link_libraries(meo_fbx_module PRIVATE meo_fbx_reader assimp::assimp)
set_target_properties(meo_fbx_module PROPERTIES
  OUTPUT_NAME meo_fbx PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${MEO_LIBRARY_OUTPUT_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(meo_fbx_module PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:-Bsymbolic")
meo_beside_core(meo_fbx_module)
meo_warnings(meo_fbx_module)
