// Versioned load options of the C ABI (capi/load_options.hpp; docs/C_API.md, "Load options").
#include "load_options.hpp"

#include <cmath>

#include "capi_internal.hpp"

namespace meo::capi {

namespace {

meo_status refuse(const char* function, const std::string& name, const std::string& what) {
  set_error(std::string(function) + ": " + name + ": " + what);
  return MEO_ERROR_INVALID_ARGUMENT;
}

}  // namespace

meo_status read_load_options(const char* function, const meo_motion_load_options* opts, MotionReadOptions* out) {
  *out = MotionReadOptions{};
  if (opts == nullptr) return MEO_OK;
  // `version` is the first field of every version; nothing past the fields of the caller's
  // version is touched.
  const unsigned int version = opts->version;
  if (version != 1 && version != 2) {
    set_error(std::string(function) + ": options version " + std::to_string(version) +
              " is not supported (this library knows versions 1 and 2)");
    return MEO_ERROR_UNSUPPORTED;
  }
  out->fps_override = opts->fps_override;
  out->unit_scale = opts->unit_scale;
  if (version >= 2) {
    if (opts->animation != nullptr) out->animation = opts->animation;
    if (opts->skin != nullptr) out->skin = opts->skin;
    if (!std::isfinite(opts->sample_fps) || opts->sample_fps < 0) {
      set_error(std::string(function) + ": options.sample_fps (" + std::to_string(opts->sample_fps) +
                ") must be 0 (the detected rate) or a positive frame rate");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    out->sample_fps = opts->sample_fps;
  }
  return MEO_OK;
}

meo_status check_load_options(const char* function, MotionFormat format, const MotionReadOptions& o,
                              const std::string& name) {
  switch (format) {
    case MotionFormat::kBvh:
      if (!o.animation.empty()) {
        return refuse(
            function, name,
            "options.animation ('" + o.animation + "') applies to glTF and FBX only; a BVH holds one animation");
      }
      if (!o.skin.empty()) return refuse(function, name, "options.skin ('" + o.skin + "') applies to glTF only");
      if (o.sample_fps != 0) {
        return refuse(function, name,
                      "options.sample_fps applies to glTF and FBX only; BVH frames are read as stored "
                      "(options.fps_override replaces the header's frame rate)");
      }
      return MEO_OK;
    case MotionFormat::kGltf:
    case MotionFormat::kGlb:
      // The same refusals read_motion_file makes (src/core/io/motion_file.cpp), for buffers too.
      if (o.unit_scale != 0 && o.unit_scale != 1) {
        return refuse(function, name,
                      "options.unit_scale: glTF lengths are metres by definition; a unit scale applies to BVH and "
                      "FBX only");
      }
      if (o.fps_override != 0) {
        return refuse(function, name,
                      "options.fps_override: a frame rate override applies to BVH only; glTF keys are resampled to "
                      "options.sample_fps");
      }
      return MEO_OK;
    case MotionFormat::kFbx:
      if (o.fps_override != 0) {
        return refuse(function, name,
                      "options.fps_override: a frame rate override applies to BVH only; FBX keys are resampled to "
                      "options.sample_fps");
      }
      if (!o.skin.empty()) {
        return refuse(
            function, name,
            "options.skin ('" + o.skin + "') applies to glTF only; an FBX reads the chosen animation's armature");
      }
      return MEO_OK;
  }
  return MEO_OK;
}

}  // namespace meo::capi
