// FBX reading (docs/FORMATS.md, "FBX"). Assimp lives in the FBX module
// (libmeo_fbx.so, src/fbx), loaded on first use like the diffusion and LLM modules, so libmeo.so
// does not link it. Without the module, reading an .fbx is kUnsupported naming what is missing.
#pragma once

#include <string>

#include "meo/core/io/motion_file.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

// The skeleton (bones of the chosen animation's armature), the animation resampled to
// options.sample_fps, lengths in metres honouring the file's unit and axis settings (a 1.8 m
// character reads as 1.8 m, Y up). Errors name the file and the problem (Assimp's own message).
Expected<Motion> read_fbx_file(const std::string& path, const MotionReadOptions& options = {});

// The animations an FBX file holds, by name.
Expected<std::vector<std::string>> list_fbx_animations(const std::string& path);

}  // namespace meo
