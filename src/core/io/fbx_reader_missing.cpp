// Placeholder until the FBX module exists: reading an .fbx is refused with kUnsupported.
#include "meo/core/io/fbx_reader.hpp"

namespace meo {

Expected<Motion> read_fbx_file(const std::string& path, const MotionReadOptions&) {
  return Unsupported(path + ": FBX reading is not built into this meo");
}

Expected<std::vector<std::string>> list_fbx_animations(const std::string& path) {
  return Unsupported(path + ": FBX reading is not built into this meo");
}

}  // namespace meo
