// Motions in and out by file extension (include/meo/core/io/motion_file.hpp; docs/FORMATS.md,
// "By extension").
#include "meo/core/io/motion_file.hpp"

#include <algorithm>
#include <cctype>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/gltf/gltf_writer.hpp"
#include "meo/core/io/fbx_reader.hpp"
#include "meo/core/io/file_output.hpp"

namespace meo {

namespace {

std::string extension_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::string supported_extensions(bool for_writing) { return for_writing ? "bvh, gltf, glb" : "bvh, gltf, glb, fbx"; }

Expected<MotionFormat> motion_format_for_path(const std::string& path, bool for_writing) {
  const std::string ext = extension_of(path);
  // No extension at all: BVH, as every path was before other formats existed (a FIFO, /dev/stdin
  // or a temporary name keeps reading and writing as it did).
  if (ext == "bvh" || ext.empty()) return MotionFormat::kBvh;
  if (ext == "gltf") return MotionFormat::kGltf;
  if (ext == "glb") return MotionFormat::kGlb;
  if (ext == "fbx") {
    if (for_writing) {
      return InvalidArgument(path +
                             ": meo does not write FBX; write glTF (.glb or .gltf), the interchange format "
                             "every DCC tool imports, or BVH");
    }
    return MotionFormat::kFbx;
  }
  return InvalidArgument(path + ": " + "unknown extension '." + ext + "'" + "; " +
                         (for_writing ? "meo writes " : "meo reads ") + supported_extensions(for_writing));
}

Expected<Motion> read_motion_file(const std::string& path, const MotionReadOptions& options) {
  auto format = motion_format_for_path(path, false);
  if (!format) return format.status();
  switch (*format) {
    case MotionFormat::kBvh: {
      BvhReadOptions o;
      o.unit_scale = options.unit_scale;
      o.fps_override = options.fps_override;
      return read_bvh_file(path, o);
    }
    case MotionFormat::kGltf:
    case MotionFormat::kGlb: {
      if (options.unit_scale != 0 && options.unit_scale != 1) {
        return InvalidArgument(path +
                               ": glTF lengths are metres by definition; a unit scale applies to BVH and FBX only");
      }
      if (options.fps_override != 0) {
        return InvalidArgument(path +
                               ": a frame rate override applies to BVH only; glTF keys are resampled to "
                               "sample_fps (--sample-fps)");
      }
      GltfReadOptions o;
      o.sample_fps = options.sample_fps;
      o.animation = options.animation;
      o.skin = options.skin;
      return read_gltf_file(path, o);
    }
    case MotionFormat::kFbx:
      return read_fbx_file(path, options);
  }
  return Status(StatusCode::kInternal, path + ": unhandled format");
}

Expected<std::string> write_motion_bytes(const Motion& motion, const std::string& path,
                                         const MotionWriteOptions& options) {
  auto format = motion_format_for_path(path, true);
  if (!format) return format.status();
  if (*format == MotionFormat::kBvh) {
    if (!options.template_path.empty()) return InvalidArgument(path + ": a template applies to glTF output only");
    BvhWriteOptions o;
    o.unit_scale = options.unit_scale;
    auto text = write_bvh_text(motion, o);
    if (!text) return Status(text.status().code(), path + ": " + text.status().message());
    return text;
  }
  GltfWriteOptions o;
  o.binary = *format == MotionFormat::kGlb;
  o.template_path = options.template_path;
  auto bytes = write_gltf_bytes(motion, o);
  if (!bytes) return Status(bytes.status().code(), path + ": " + bytes.status().message());
  return bytes;
}

Status write_motion_file(const Motion& motion, const std::string& path, const MotionWriteOptions& options) {
  auto format = motion_format_for_path(path, true);
  if (!format) return format.status();
  if (*format == MotionFormat::kBvh && options.template_path.empty()) {
    BvhWriteOptions o;
    o.unit_scale = options.unit_scale;
    return write_bvh_file(motion, path, o);  // the BVH path, unchanged
  }
  auto bytes = write_motion_bytes(motion, path, options);
  if (!bytes) return bytes.status();
  return write_file_atomic(path, *bytes);
}

Expected<MotionFileContents> list_motion_file_contents(const std::string& path) {
  auto format = motion_format_for_path(path, false);
  if (!format) return format.status();
  MotionFileContents c;
  switch (*format) {
    case MotionFormat::kBvh:
      c.animations.push_back("");
      return c;
    case MotionFormat::kGltf:
    case MotionFormat::kGlb: {
      auto g = list_gltf_contents(path);
      if (!g) return g.status();
      c.animations = g->animations;
      c.skins = g->skins;
      return c;
    }
    case MotionFormat::kFbx: {
      auto a = list_fbx_animations(path);
      if (!a) return a.status();
      c.animations = *a;
      return c;
    }
  }
  return c;
}

}  // namespace meo
