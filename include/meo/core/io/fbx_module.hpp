// The FBX reader as a module (docs/FORMATS.md, "FBX"): libmeo_fbx.so (src/fbx) links Assimp
// and exports meo_fbx_module_v1(), the table below; read_fbx_file() (meo/core/io/fbx_reader.hpp)
// loads it on first use (meo/core/module_loader.hpp), so libmeo.so and the CLI never link Assimp.
// The table passes C++ types between two builds of the same sources; its ABI string must match
// exactly. The module keeps its own copy of the core, so the host's limits travel with each call.
#pragma once

#include <string>
#include <vector>

#include "meo/core/io/motion_file.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/log.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo::fbx {

struct FbxModule {
  const char* abi;  // first member: open_module() checks it
  // read_fbx_file and list_fbx_animations (meo/core/io/fbx_reader.hpp); the module links the host's
  // core, so the host's limits and log sink apply.
  Expected<Motion> (*read)(const std::string& path, const MotionReadOptions& options);
  Expected<std::vector<std::string>> (*list_animations)(const std::string& path);
};

// Loads libmeo_fbx.so on first use (thread-safe); kUnsupported names what is missing.
Expected<const FbxModule*> fbx_module();

}  // namespace meo::fbx

extern "C" const meo::fbx::FbxModule* meo_fbx_module_v1(void);
