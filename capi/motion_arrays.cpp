// The in-memory motions of include/meo/meo_motion.h: motions from arrays, arrays back from any
// motion, BVH from and to memory buffers. Validation lives in src/core/motion_build.cpp.
#include <cctype>
#include <cstdlib>
#include <cstring>

#include "capi_internal.hpp"
#include "load_options.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/gltf/gltf_reader.hpp"
#include "meo/core/io/motion_file.hpp"
#include "meo/core/motion_build.hpp"

using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::set_error;
using meo::capi::to_c;

namespace {

meo_status invalid(const char* function, const std::string& what) {
  set_error(std::string(function) + ": " + what);
  return MEO_ERROR_INVALID_ARGUMENT;
}

meo_status too_small(const char* function, size_t have, size_t need, const char* unit) {
  set_error(std::string(function) + ": argument 'out' holds " + std::to_string(have) + " " + unit + " (out_len), " +
            std::to_string(need) + " needed");
  return MEO_ERROR_OUT_OF_RANGE;
}

// Frames [first, first + count) of `m`; count >= 0.
meo_status check_frames(const char* function, const meo::Motion& m, int32_t first, int32_t count) {
  if (first < 0 || count < 0 || static_cast<int64_t>(first) + count > m.frame_count()) {
    set_error(std::string(function) + ": frames [" + std::to_string(first) + ", " +
              std::to_string(static_cast<int64_t>(first) + count) +
              ") (arguments 'first_frame', 'frame_count') are outside the motion's " + std::to_string(m.frame_count()) +
              " frames");
    return MEO_ERROR_OUT_OF_RANGE;
  }
  return MEO_OK;
}

// The format the name's extension names (motion_format_for_path; no name, no extension or an
// unknown one: BVH, as meo_motion_load_memory always read).
meo::MotionFormat format_by_name(const char* name) {
  if (name == nullptr) return meo::MotionFormat::kBvh;
  auto f = meo::motion_format_for_path(name, false);
  return f ? *f : meo::MotionFormat::kBvh;
}

}  // namespace

extern "C" {

MEO_API meo_status meo_motion_create(meo_motion** out, const meo_skeleton_desc* skeleton, double fps,
                                     int32_t frame_count, const double* local_rotations, size_t rotations_len,
                                     const double* root_translations, size_t translations_len) {
  static const char* kFn = "meo_motion_create";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    *out = nullptr;
    if (skeleton == nullptr) return null_argument(kFn, "skeleton");
    if (skeleton->version != MEO_SKELETON_DESC_VERSION) {
      set_error(std::string(kFn) + ": skeleton->version " + std::to_string(skeleton->version) +
                " is not supported (this library knows version " + std::to_string(MEO_SKELETON_DESC_VERSION) + ")");
      return MEO_ERROR_UNSUPPORTED;
    }
    if (skeleton->joint_count >= 1) {  // a zero count is reported below, before any NULL array
      if (skeleton->names == nullptr) return null_argument(kFn, "skeleton->names");
      if (skeleton->parents == nullptr) return null_argument(kFn, "skeleton->parents");
      if (skeleton->rest_offsets == nullptr) return null_argument(kFn, "skeleton->rest_offsets");
    }
    if (local_rotations == nullptr) return null_argument(kFn, "local_rotations");
    if (root_translations == nullptr) return null_argument(kFn, "root_translations");
    meo::MotionArrays a;
    a.joint_count = skeleton->joint_count;
    a.names = skeleton->names;
    a.parents = skeleton->parents;
    a.rest_offsets = skeleton->rest_offsets;
    a.rest_rotations = skeleton->rest_rotations;
    a.unit_scale = skeleton->unit_scale;
    a.fps = fps;
    a.frame_count = frame_count;
    a.local_rotations = {local_rotations, rotations_len};
    a.root_translations = {root_translations, translations_len};
    auto m = meo::build_motion(a);
    if (!m) return invalid(kFn, m.status().message());
    *out = new meo_motion{std::move(m).value(), std::nullopt};
    return MEO_OK;
  });
}

MEO_API double meo_motion_unit_scale(const meo_motion* motion) {
  return motion == nullptr ? 0.0 : motion->motion.source_unit_scale();
}

MEO_API meo_status meo_motion_parents(int32_t* out, size_t out_len, const meo_motion* motion) {
  static const char* kFn = "meo_motion_parents";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    if (motion == nullptr) return null_argument(kFn, "motion");
    const meo::Skeleton& sk = motion->motion.skeleton();
    const size_t need = static_cast<size_t>(sk.joint_count());
    if (out_len < need) return too_small(kFn, out_len, need, "int32s");
    for (int j = 0; j < sk.joint_count(); ++j) out[j] = sk.parent(j);
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_rest_offsets(double* out, size_t out_len, const meo_motion* motion) {
  static const char* kFn = "meo_motion_rest_offsets";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    if (motion == nullptr) return null_argument(kFn, "motion");
    const meo::Skeleton& sk = motion->motion.skeleton();
    const size_t need = static_cast<size_t>(sk.joint_count()) * 3;
    if (out_len < need) return too_small(kFn, out_len, need, "doubles");
    for (int j = 0; j < sk.joint_count(); ++j) {
      for (int k = 0; k < 3; ++k) out[static_cast<size_t>(j) * 3 + static_cast<size_t>(k)] = sk.joint(j).offset[k];
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_local_rotations(double* out, size_t out_len, const meo_motion* motion,
                                              int32_t first_frame, int32_t frame_count, const double* rest_rotations) {
  static const char* kFn = "meo_motion_local_rotations";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    if (motion == nullptr) return null_argument(kFn, "motion");
    const meo::Motion& m = motion->motion;
    if (meo_status st = check_frames(kFn, m, first_frame, frame_count); st != MEO_OK) return st;
    const size_t joints = static_cast<size_t>(m.joint_count());
    const size_t need = static_cast<size_t>(frame_count) * joints * 4;
    if (out_len < need) return too_small(kFn, out_len, need, "doubles");
    std::vector<meo::Quat> inverse_rest;
    if (rest_rotations != nullptr) {
      auto rest = meo::rest_rotations_from(rest_rotations, m.joint_count());
      if (!rest) return invalid(kFn, rest.status().message());
      for (const meo::Quat& q : *rest) inverse_rest.push_back(q.conjugate());
    }
    for (int32_t f = 0; f < frame_count; ++f) {
      for (size_t j = 0; j < joints; ++j) {
        meo::Quat q = m.rotation(first_frame + f, static_cast<int>(j));
        if (!inverse_rest.empty()) q = (inverse_rest[j] * q).normalized();
        double* o = out + (static_cast<size_t>(f) * joints + j) * 4;
        o[0] = q.x();
        o[1] = q.y();
        o[2] = q.z();
        o[3] = q.w();
      }
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_root_translations(double* out, size_t out_len, const meo_motion* motion,
                                                int32_t first_frame, int32_t frame_count) {
  static const char* kFn = "meo_motion_root_translations";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    if (motion == nullptr) return null_argument(kFn, "motion");
    const meo::Motion& m = motion->motion;
    if (meo_status st = check_frames(kFn, m, first_frame, frame_count); st != MEO_OK) return st;
    const size_t need = static_cast<size_t>(frame_count) * 3;
    if (out_len < need) return too_small(kFn, out_len, need, "doubles");
    for (int32_t f = 0; f < frame_count; ++f) {
      const meo::Vec3 t = m.root_translation(first_frame + f);
      for (int k = 0; k < 3; ++k) out[static_cast<size_t>(f) * 3 + static_cast<size_t>(k)] = t[k];
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_load_memory(meo_motion** out, const void* data, size_t size, const char* name,
                                          const meo_motion_load_options* opts) {
  static const char* kFn = "meo_motion_load_memory";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    *out = nullptr;
    if (data == nullptr) return null_argument(kFn, "data");
    meo::MotionReadOptions o;
    if (meo_status st = meo::capi::read_load_options(kFn, opts, &o); st != MEO_OK) return st;
    const std::string label = name != nullptr ? std::string(name) : std::string("<memory>");
    const std::string_view bytes(static_cast<const char*>(data), size);
    // GLB by its magic, glTF JSON by its name, else BVH (include/meo/meo_motion.h); what the name or
    // the bytes say that the BVH reader would only misreport as a bad first line is refused here.
    const meo::MotionFormat named = format_by_name(name);
    const bool glb_bytes = bytes.substr(0, 4) == "glTF";
    const bool fbx_bytes =
        bytes.substr(0, 18) == "Kaydara FBX Binary" || bytes.substr(0, 20).find("FBXHeader") != std::string_view::npos;
    if (!glb_bytes && (named == meo::MotionFormat::kFbx || fbx_bytes)) {
      set_error(std::string(kFn) + ": " + label +
                ": FBX is read from files only (through the FBX module); save the bytes to a .fbx file and use "
                "meo_motion_load");
      return MEO_ERROR_UNSUPPORTED;
    }
    if (!glb_bytes && named == meo::MotionFormat::kGlb) {
      set_error(std::string(kFn) + ": " + label + ": not a GLB: a GLB starts with the 4 bytes 'glTF'" +
                (bytes.size() < 4 ? " and this buffer has only " + std::to_string(bytes.size()) : std::string()));
      return MEO_ERROR_PARSE;
    }
    const meo::MotionFormat format = glb_bytes                           ? meo::MotionFormat::kGlb
                                     : named == meo::MotionFormat::kGltf ? named
                                                                         : meo::MotionFormat::kBvh;
    if (meo_status st = meo::capi::check_load_options(kFn, format, o, label); st != MEO_OK) return st;
    auto read = [&]() -> meo::Expected<meo::Motion> {
      if (format == meo::MotionFormat::kBvh) {
        meo::BvhReadOptions b;
        b.fps_override = o.fps_override;
        b.unit_scale = o.unit_scale;
        return meo::read_bvh_string(bytes, b, label);
      }
      meo::GltfReadOptions g;
      g.sample_fps = o.sample_fps;
      g.animation = o.animation;
      g.skin = o.skin;
      // No base folder: only embedded buffers are read; an external URI is an error naming it.
      return meo::read_gltf_memory(bytes, g, label, "");
    };
    auto m = read();
    if (!m) return to_c(m.status());
    *out = new meo_motion{std::move(m).value(), std::nullopt};
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_save_memory(char** out, size_t* out_size, const meo_motion* motion) {
  static const char* kFn = "meo_motion_save_memory";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    *out = nullptr;
    if (out_size != nullptr) *out_size = 0;
    if (motion == nullptr) return null_argument(kFn, "motion");
    // The writer's refusals (a non-finite value, an output past its limit) are errors, never "".
    auto text = meo::write_bvh_text(motion->motion);
    if (!text.ok()) return to_c(text.status());
    if (meo_status st = meo::capi::copy_string(out, text.value(), kFn); st != MEO_OK) return st;
    if (out_size != nullptr) *out_size = text.value().size();
    return MEO_OK;
  });
}
}
