// FBX through Assimp (docs/FORMATS.md, "FBX"): the code inside libmeo_fbx.so. Hosts call
// meo::read_fbx_file (meo/core/io/fbx_reader.hpp), which loads the module; only src/fbx includes
// Assimp.
#pragma once

#include <string>
#include <vector>

#include "meo/core/io/motion_file.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo::fbx {

// The skeleton and the chosen animation of an FBX file, as read_fbx_file documents, under the
// process's limits (include/meo/core/limits.hpp). Assimp runs on a thread of its own with a large
// stack, after a pre-scan of the records (meo/fbx/fbx_prescan.hpp) bounded the file's depth, nodes,
// keys and arrays (docs/LIMITS.md, "FBX files").
Expected<Motion> read_fbx_with_assimp(const std::string& path, const MotionReadOptions& options);

// The same from the bytes of an FBX file; `name` stands for the file in messages (the fuzzer).
Expected<Motion> read_fbx_memory_with_assimp(const std::string& bytes, const std::string& name,
                                             const MotionReadOptions& options);

// The names of the file's animations, in file order.
Expected<std::vector<std::string>> list_fbx_animations_with_assimp(const std::string& path);

}  // namespace meo::fbx
