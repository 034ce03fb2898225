// glTF 2.0 reader (.gltf and .glb; docs/FORMATS.md, "glTF 2.0"). The skeleton is the
// chosen skin's joints (joined up to their common ancestor node), or without a skin the subtree
// under the animated nodes' common ancestor; non-joint ancestors of the skeleton root (scene
// transforms, an armature's 0.01 scale) are folded into the root and the offsets, so world
// positions are those the file describes, in metres (glTF's unit), Y up. Translation and rotation
// channels (LINEAR, STEP, CUBICSPLINE) are resampled to a frame rate. Every count the file
// declares is checked against the process-wide limits (meo/core/limits.hpp) before allocating,
// every index and byte range before it is followed; errors name the file and the problem.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct GltfReadOptions {
  // Frames per second the keys are resampled to. 0 = detected from the key times (the median key
  // interval, snapped to a whole rate within 0.01), 30 when they do not tell.
  double sample_fps = 0.0;
  // Animation by name or zero-based index; "" = the first. A file without animations reads as one
  // frame of its rest pose.
  std::string animation;
  // Skin by name or zero-based index; "" = the first, or the node hierarchy without skins.
  std::string skin;
};

Expected<Motion> read_gltf_file(const std::string& path, const GltfReadOptions& options = {});

// Same, from the bytes of a .gltf (JSON) or .glb in memory; `name` is used in messages. External
// buffers are read relative to `base_dir` ("" = none are read).
Expected<Motion> read_gltf_memory(std::string_view bytes, const GltfReadOptions& options = {},
                                  const std::string& name = "<memory>", const std::string& base_dir = "");

// The names of a file's animations and skins ("animation N"/"skin N" for unnamed ones).
struct GltfContents {
  std::vector<std::string> animations;
  std::vector<std::string> skins;
};
Expected<GltfContents> list_gltf_contents(const std::string& path);

}  // namespace meo
