// Reading and writing motions by file extension (docs/FORMATS.md, "By extension"): .bvh,
// .gltf and .glb (glTF 2.0, read and write), .fbx (read only, through the FBX module). Every entry
// point that takes a path (CLI, C ABI, Python) goes through these two functions, so the format
// follows the extension everywhere; an unknown extension is an error naming the supported ones.
#pragma once

#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

enum class MotionFormat { kBvh, kGltf, kGlb, kFbx };

// The format a path's extension names (case-insensitive); a path without an extension is BVH (as
// every path was before meo read other formats). kInvalidArgument names the extension and the
// supported ones; `for_writing` refuses formats meo can only read.
Expected<MotionFormat> motion_format_for_path(const std::string& path, bool for_writing);

// "bvh, gltf, glb, fbx" (reading) or "bvh, gltf, glb" (writing), for messages and help texts.
std::string supported_extensions(bool for_writing);

struct MotionReadOptions {
  // Metres per file unit. 0 = BVH: detect; glTF: metres (the format's unit); FBX: the file's own
  // unit setting.
  double unit_scale = 0.0;
  // BVH: frame rate instead of the header's Frame Time. 0 = the header.
  double fps_override = 0.0;
  // glTF/FBX: the frame rate keys are resampled to. 0 = detected from the key times (30 when
  // they do not tell).
  double sample_fps = 0.0;
  // glTF/FBX: which animation, by name or zero-based index. "" = the first.
  std::string animation;
  // glTF: which skin, by name or zero-based index. "" = the first (or the node hierarchy when
  // the file has no skin).
  std::string skin;
};

Expected<Motion> read_motion_file(const std::string& path, const MotionReadOptions& options = {});

struct MotionWriteOptions {
  // BVH: metres per file unit, 0 = the unit the motion was read in. glTF is always metres, Y up.
  double unit_scale = 0.0;
  // glTF: a glTF/GLB file whose meshes, skins and materials are kept, only its animation being
  // replaced by the motion's (the motion must have been read from it, or share its joint names).
  // "" = write nodes, a skin and one animation.
  std::string template_path;
};

// The bytes write_motion_file writes to `path` (the format its extension names), for callers
// that commit several outputs together (OutputBatch). Errors name `path`.
Expected<std::string> write_motion_bytes(const Motion& motion, const std::string& path,
                                         const MotionWriteOptions& options = {});

// Writes atomically (meo/core/io/file_output.hpp): a refusal leaves any existing file untouched.
Status write_motion_file(const Motion& motion, const std::string& path, const MotionWriteOptions& options = {});

// The animations (and skins) a glTF or FBX file holds, by name, for `meo info`. BVH: one unnamed.
struct MotionFileContents {
  std::vector<std::string> animations;
  std::vector<std::string> skins;
};
Expected<MotionFileContents> list_motion_file_contents(const std::string& path);

}  // namespace meo
