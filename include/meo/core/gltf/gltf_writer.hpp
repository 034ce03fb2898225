// glTF 2.0 writer (docs/FORMATS.md, "glTF 2.0"): one node per joint (rest translation =
// the joint's offset, rest rotation identity), a skin over them with inverse bind matrices, and
// one animation with LINEAR rotation channels for every joint with rotation and translation
// channels for every translating joint, key times f / fps. Metres, Y up. meo's channel layout and
// end sites are kept in each node's extras ("meo"), so a BVH read back from the glTF writes as the
// original did.
#pragma once

#include <string>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo {

struct GltfWriteOptions {
  bool binary = false;  // GLB instead of glTF JSON (buffers embedded as a data URI)
  // A .gltf/.glb whose meshes, skins, materials and nodes are kept, only its animations replaced
  // by the motion's (joints matched by node name; every motion joint must name a node). The
  // template's scene transforms above the skeleton root are unfolded again; its time base is kept
  // (key f at the template's first key time + f / fps, as its reading put that time at frame 0);
  // the accessors, buffer views and buffer bytes only its old animations used are dropped.
  // "" = none.
  std::string template_path;
};

// The file's bytes. Errors: a motion without frames, values that are not finite, a joint the
// template lacks (kInvalidArgument naming it), a template that does not read.
Expected<std::string> write_gltf_bytes(const Motion& motion, const GltfWriteOptions& options = {});

// Written atomically (meo/core/io/file_output.hpp): on any error the file at `path` is untouched.
Status write_gltf_file(const Motion& motion, const std::string& path, const GltfWriteOptions& options = {});

}  // namespace meo
