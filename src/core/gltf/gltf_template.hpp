// Internal to src/core/gltf (docs/FORMATS.md, "glTF 2.0"): a template model made ready
// for the writer's new animation.
#pragma once

#include <string>

#include "gltf_internal.hpp"

namespace meo::gltf {

// The template's time base: the earliest key time of its first animation (Blender exports start at
// 1/60 s, not 0), 0 when it has none. The reader maps that time to frame 0 (gltf_reader.cpp), so
// the writer adds it back.
Expected<double> first_key_time(const tinygltf::Model& model, const std::string& name);

// Removes every animation, then every accessor only those animations used, every buffer view only
// those accessors used and those views' bytes (each buffer compacted, views shifted, 4-byte
// alignment kept), and any buffer left empty (buffer 0 is kept: the new animation goes there).
// Accessors and views that anything else names (meshes, skins, images, sparse accessors, the
// KHR_draco_mesh_compression extension, views with extensions of their own) are kept.
void drop_animations(tinygltf::Model* model);

}  // namespace meo::gltf
